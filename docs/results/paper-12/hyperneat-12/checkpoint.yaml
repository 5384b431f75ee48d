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

rng: 244825929098730082 15607094582632571757 5453996303611261874 10947360659692765640 4016618730189151730 11517946057842032581 7431421008307543091 15399341610147861871 1753425445427140190 11229916696279683134 11738326826481378390 12478973531675593780 4518366101828873840 3003594571071745045 4616947827688770338 1218273076608716111 985566139452725064 17233959801799042483 2213288099826661977 1298350713952989628 4891836951342715572 7560773831906703517 10010403176955581980 13251592314154471161 17443250170939121178 392303741276791678 845729589949002541 10894010504657130319 8587342438617452315 6373438528855158615 8938642068444434889 10233608543004545008 17040597202729078258 14395138445194690081 17070755529818082217 11436926467118611159 10945206968885601063 3997698774414653859 7917418590867599951 13871206211033111158 18119558683181624021 5731779743469178000 183747541582411966 14456298969982308079 6286200812622442514 16553511515965754057 4078749666717990875 8667674705525495924 9427828853664211667 12840382758083000304 18410406219460657950 14162543750501348551 5922858683389494724 4605728395059030809 4988530147718573976 14197117890454001269 2673144369816006571 6610774846224698897 11078195599606272864 12090042240581336676 13428930631332438624 3953076742692972352 11039418932100589891 4152847262778640526 8754069927601682993 8618630792436456497 7649992531718435748 14272251304048675728 17660736449158905121 6220747845247433686 9707491083132542612 1099712331440886712 8965518831142099927 14103269720995879946 10148650047959321439 7350161340194987846 16475054186904167425 16004670714296709190 9958348895520194079 6419441593153569827 5912226676520432159 5523680433002218428 6768557863631942407 9963617514099180187 7314841495962817918 9160640647130770986 11474762206329049276 4160733695904909251 397215087020877402 17226128888793677258 6276801408949013689 11927033041621248425 9887276864079979126 7103805221707956306 16124252826231304758 7844051518304042209 14351179226143107423 16355775861084018309 16775056240007781632 3888027312548508218 13850684222065343621 7822299656267466458 8432939650056886286 3790078684686860037 11199294664433815829 13258254598590939768 15802937465743308574 8903167961957359165 15340443331839040883 1569375823638352365 14445134824837195814 7753715757715074786 3278802012574105011 5920903831492772792 7486011484915973723 7440126483662605516 2080011957513171387 10401975320324597772 6746760143589556527 9219124391929232058 1996412234287235091 38551743578472871 1687123098772148409 6891393314734101595 16868296544398122042 15263463284798860113 4243436551804614110 12652103788958685913 10146152924619721624 18325741690107865281 17217462224391175975 17014205937928885570 10886896623026996205 6644940104914481000 1400312516022351953 12473676724678664411 9175457081068269194 17525746510349567368 17418668049091639760 16149186804193822233 14394362166832297192 14089293958603705466 17522768292585329476 6390916230109352909 16587535493900952971 17839315918900128182 8572471424067793265 9166144638849928388 11929798955970354542 14485160367798863490 877724722532326691 17067189627474536741 6637272930261224252 1925948648002016274 911808239123230765 15067450552659782743 6368255729301579103 18354875441295953429 7269231843582632689 311166515827423292 6288060616198131549 1047184831651649449 17585172336691067107 13409729466295570366 7441633784976943948 12305839434026993442 7931803962724846204 410469383013033841 14230366820966957896 2765190909583565519 129548107127455273 10712764300723279647 9364101935820699391 8995048095377913325 6843966309842989143 8586940214961211400 5668691377715479865 15933898671905778207 3246354500778364203 1503982907894608714 5866684946645679971 7770127066918958477 4434217683631529339 3747326225053978171 3186036119362009899 14833959688533943853 9265887374261762981 18342407463155443717 4479591384621441883 10177185994437183071 8723099701603717469 16354160650343450990 2641486956904399443 11920197677445665478 1832602566810280004 11715080033082286919 14766549743528618918 14996319129586629675 8953979200839450105 7879630247853680826 11621673648433676498 7487257098407867394 15031575484758589183 7131723373746771325 5802090854296443009 15782873662988218587 16991219346456079852 8621402548999082143 17242337033797060107 2102134755611070900 3737961550062047735 5881205238945339377 5148504417878610725 13708600428513329589 14177606505495565527 12165268897547513959 864749462351653347 15913776945467442088 3953238914884630963 1147607393524121331 12469628040472284839 14679503612737240348 6376375317158106141 5596569867830648563 1674405035566622917 13977424165615654049 14979893367356763996 13476100750314258294 15131631101050966483 14876800137303592704 8315958886313327888 8847751722883284423 5079990262552416259 12411393897908302832 13611471968666422274 16686575450091018078 4600664745662536736 11176080536451762684 17975494409569868321 8504516086425414552 7499865603112556356 544977876566524364 17383117220847275490 15271636802379950819 16348392178629533090 12334675449000680740 3541239882788127431 17433540330034274169 8406283351278939919 17566167110385442444 17449994461087441534 5238927826732732080 2946660728959153177 16205662431530094229 1746954377894185192 13221183556617572684 13339020921895783574 17591910557311991743 8516957466335704656 2824690089913078236 15697046389530024273 7402579480139808166 2913553060527854877 12739864145398096864 11338716013730887365 4763827903814706462 17666996505860666510 2477593879907485583 5138259432003342107 10364569310545925364 17169962050849729999 1242233598446446114 16997580177082265666 1400771034973620824 3065019564757684200 3062079583127317159 11022146616488800226 4290187758659273927 4951025415278460495 3884972540682336124 17520907809067448867 12316070935475444077 427597683546524682 4245464488486297039 15614792285645793937 953242219730956808 16354850421995448079 3450268578109341498 17128717656664753963 8714172144276314026 11690403500998826083 14469169033946907372 5096694734939163725 17325958750151863684 8440479198963539118 11661309367439552726 3566283679994904947 5313828064644151153 17288980709556646417 14862519029655201853 12511216440773546293 9813810583383126477 11248709449727743824 6575944863088399321 2673899742280630677 3722922361700925346 17935653926974899103 15982161934691315164 3083415706053336875 7319093393337060785 6434008243494998037 15204632833782096230 268
next_genome_id: 10100
next_species_id: 39
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 12, 20], [1, 5, 1], [1, 6, 6], [1, 8, 12], [2, 5, 2], [2, 6, 7], [2, 9, 14], [3, 5, 3], [3, 6, 8], [3, 11, 18], [4, 5, 4], [4, 6, 9], [4, 10, 16], [7, 5, 11], [8, 5, 13], [9, 6, 15], [10, 5, 17], [11, 5, 19], [12, 6, 21]]
  splits: [[0, 5, 7], [0, 6, 12], [1, 5, 8], [2, 6, 9], [3, 5, 11], [4, 5, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0437873798660444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7873268249244016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2541289691688509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7709344860117543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7116339116628962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2197913517402976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9404063099077202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0042837425848856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8238843195479726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6851943355617838, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.061192278658866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1160035611949937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2541289691688509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.011991084076927616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7116339116628962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0824835061426259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5844805757172864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0042837425848856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3485695294498625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0973387460287127, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1817953522579112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27951408769579467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1909702661921253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9215965627754377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2906063600679565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9553232853822133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.940279272495377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9929559585298875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4510939297072043, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4019412358411572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6647645313264547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9957168559905232, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40449514049774193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2906063600679565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9553232853822133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5844805757172864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8228464619773095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4510939297072043, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7929722194005384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6611874798572015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1909702661921253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7709344860117543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.535368455568952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2197913517402976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.940279272495377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0413888106781672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8238843195479726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6851943355617838, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -6.367255708049411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3328634583465677, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06855948914771304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.81740830634184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8274619207208105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.01697734233122894, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5388642702703499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9472237922346742, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.061231439291657086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.943528918856602, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0437873798660444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27951408769579467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2541289691688509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.011991084076927616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29552759475427387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686015763044888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22909394029700986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5992180905258317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.482234942581831, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0973387460287127, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1074019717691588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9278775601462936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5050395038468352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4708275486042492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3038571458810426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2197913517402976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5844805757172864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0042837425848856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8238843195479726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6851943355617838, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.001639146291607, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7873268249244016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2541289691688509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3775751492442432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1408875045444535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2370253306103463, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0231657488169814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0042837425848856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5766193093325458, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6851943355617838, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.338509762479489, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6611874798572015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17609719223937173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.81740830634184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8274619207208105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2197913517402976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8582084577343483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0413888106781672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.061231439291657086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.056699440343187, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.39407742740788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.4527449660808935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1466296671847656, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7709344860117543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9580431757440746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47111346598797676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.053346559475371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1355273209628987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5972823322899143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6851943355617838, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1366292269466405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6647645313264547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01221487453006631, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.011991084076927616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2906063600679565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9553232853822133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2033744389568435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5656643900934153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4510939297072043, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -6.367255708049411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27951408769579467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17609719223937173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.776419772608437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6060095567514372, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8756736306325061, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5844805757172864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.424507769056546, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.061231439291657086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6959937588789846, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.693988890557297, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.58824508749432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1909702661921253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4708275486042492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2906063600679565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7771220867381792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9735168729853005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24069332080049133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7616730293867997, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.018489348813019557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6647645313264547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.542364674976828, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4708275486042492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2906063600679565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7331996174891849, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5844805757172864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5656643900934153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3015581052791456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4510939297072043, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.29465969155603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.4527449660808935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4117930842795174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19143457195152136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.562026735655941, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47111346598797676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5844805757172864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5656643900934153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8238843195479726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.506965482326458, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -6.367255708049411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9849781701794118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17609719223937173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.81740830634184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8274619207208105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4468181796553713, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5844805757172864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7794384964134076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.011952896564169875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9702933888092473, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0437873798660444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7873268249244016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2541289691688509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0981967775637307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1044496558735872, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2197913517402976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9404063099077202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0042837425848856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8238843195479726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0135761737771136, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.261451875678512, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7873268249244016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2541289691688509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7709344860117543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7116339116628962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6424178855346085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9404063099077202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9929559585298875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8238843195479726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1490643549650463, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0437873798660444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7873268249244016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2541289691688509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7709344860117543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.058855654140486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2197913517402976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9404063099077202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0894559226269607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8238843195479726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5203841538472977, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4019412358411572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27951408769579467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1909702661921253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40449514049774193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5444461770640058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8756736306325061, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0677364875034714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7024645001371934, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6957748803950718, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0437873798660444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4417330162822886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4280705115020705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3260390083988285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.360569550780818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2197913517402976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7214242578597447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0042837425848856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1285228835081345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6851943355617838, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.263860441387219, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27951408769579467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48023442588179344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4358527184332712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6060095567514372, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3836279843621324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0413787852246195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9929559585298875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7543816108720371, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14355503996755092, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.018489348813019557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.58824508749432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1909702661921253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4708275486042492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4051206409734813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2203414452371795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5844805757172864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49434345969882393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8284001686865237, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6424146840009632, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27951408769579467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48023442588179344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4358527184332712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6060095567514372, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6424178855346085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8551820462848188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9929559585298875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7543816108720371, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6130927699430218, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8871708709064388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27951408769579467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1735114412724592, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7709344860117543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6045730906263789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8756736306325061, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0743138818608986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09366930107567417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.482234942581831, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.116683785110716, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -6.624366966362875, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27951408769579467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17609719223937173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7709344860117543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7788659595351491, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4468181796553713, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7214242578597447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9695283297318061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19356351283614848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6957748803950718, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4019412358411572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6647645313264547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1909702661921253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40449514049774193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10589614354658106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4708505509009113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5844805757172864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5656643900934153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29510626466745227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4510939297072043, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -6.367255708049411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9849781701794118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1227482245507276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.81740830634184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8274619207208105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4468181796553713, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4955855252526167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.430189242141792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16789250940069958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.229060726686391, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12427446340292779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27951408769579467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48023442588179344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4358527184332712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6060095567514372, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6424178855346085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.940279272495377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9929559585298875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7543816108720371, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2945115656214288, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.018489348813019557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.336105445945563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48023442588179344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4358527184332712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2906063600679565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.140992134513281, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.940279272495377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24069332080049133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6130927699430218, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03865217898386719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7873268249244016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17609719223937173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4485306549241068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7805903798883633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2197913517402976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6945432245419605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.430189242141792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5766193093325458, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6851943355617838, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4019412358411572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6647645313264547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1909702661921253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40449514049774193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4895741629250573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9553232853822133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5844805757172864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1809383518932024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2929939785763356, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -6.367255708049411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9849781701794118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15613817495185625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.81740830634184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8274619207208105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.01697734233122894, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9618467373028993, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.430189242141792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.061231439291657086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6959937588789846, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3462555174942246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6146427166881052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2541289691688509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14061158807131388, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6060095567514372, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9592764052447225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5844805757172864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8441663307143497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3485695294498625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5325669573073286, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4019412358411572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6647645313264547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1909702661921253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.81740830634184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2906063600679565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.726447827530392, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.880008102589328, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5656643900934153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22261493877238753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3809909264943054, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.018489348813019557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.58824508749432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48023442588179344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4708275486042492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2906063600679565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7771220867381792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7681981845718189, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24069332080049133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.509346091597344, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8224054366496754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.4527449660808935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18952847985919108, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5113333895192531, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7116339116628962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7981441867707861, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9404063099077202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0244120084758936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4086639058979664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.506965482326458, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -6.067923662336451, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9849781701794118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03209243774149875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4689109015088964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5626731920363586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.01697734233122894, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5844805757172864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.430189242141792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.061231439291657086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6959937588789846, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7929722194005384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9849781701794118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17609719223937173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.81740830634184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.535368455568952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2197913517402976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5844805757172864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0413888106781672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8238843195479726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7534984654837236, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -6.367255708049411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.58824508749432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1909702661921253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4708275486042492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3065836756337277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7771220867381792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5844805757172864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6813083409601908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6959937588789846, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0437873798660444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6238945246787482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2541289691688509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0079655368303764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1408875045444535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1159656428865397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9404063099077202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.294565903292992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5766193093325458, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6851943355617838, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.458394081820231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9818105364558076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1909702661921253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7709344860117543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.535368455568952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6319592498920478, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.940279272495377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0413888106781672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8238843195479726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6851943355617838, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7748453536610387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.333582344437255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7283563363220238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7709344860117543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1242393683142757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2197913517402976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6166631470822024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0413888106781672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8238843195479726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0973387460287127, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4282803338668595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.4527449660808935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1466296671847656, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40449514049774193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3908940768976716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9553232853822133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5844805757172864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0051367678410854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8238843195479726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.63149973725243, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -6.420362221515041, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6647645313264547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17609719223937173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8274619207208105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.01697734233122894, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5844805757172864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8949244130295928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16361879831184947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4510939297072043, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.849222031165017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.134087630287228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6258557664831903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5150270210276271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.833202440341203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31794634028894025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.507304066105581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9758610552268914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5308602215062114, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2978474909242323, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.403504977479564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6258557664831903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27701126946014343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.504349927157491, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5891819856324491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5844805757172864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.960439763997626, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5490553445616776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.45496971713992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07526020673366757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19978628172167118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.251904334536854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6523112801905985, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.507304066105581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8976297469257154, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.849222031165017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.134087630287228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6310241797301367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32107366461824066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.833202440341203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6103278427466927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8138359595943556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1164883696252499, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6634227681082083, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.760825962593096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7937879892820345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19281802714523777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7701332364394222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.951026091762864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3885571933498946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4949309811492277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.115539734556223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7170274673925299, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.872433782315926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.403504977479564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0461619926308134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18002135598892488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.104846318928905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5891819856324491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5844805757172864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0973387460287127, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1169548690407096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.148305170072569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19281802714523777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7701332364394222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.833202440341203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7240100511691179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4949309811492277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.115539734556223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49118572237776537, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4679899638245604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.45496971713992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19281802714523777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19978628172167118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.251904334536854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8772881370455078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3626804299985853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3608230640786876, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.849222031165017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.148305170072569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6258557664831903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32107366461824066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.833202440341203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2753987405337734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.643613713440468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6610877223364816, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8309023925331993, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.58824508749432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2395248882744988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2156646549351928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.504349927157491, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.826727109798833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4354531182976968, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3432257663019977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0381833133018423, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.960439763997626, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8396602985096804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.148305170072569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19281802714523777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5150270210276271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.833202440341203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31794634028894025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.682351493836262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9681239083033963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5308602215062114, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43204076687220166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.148305170072569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19281802714523777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.103627469198934, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.833202440341203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2331297428107821, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.507304066105581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5231949348357645, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9530218542333216, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7411048945354608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.403504977479564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6258557664831903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2871499229348916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.197212691142746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5891819856324491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1150384257041686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5287551095132874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0973387460287127, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1999119082938539, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.45496971713992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6258557664831903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7932581610228628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.251904334536854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31794634028894025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.033200273915149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8224008781237526, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5811364949395585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.58824508749432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19281802714523777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0410208157024687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.951026091762864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7990975900990833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.399473422137255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.115539734556223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0381833133018423, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.960439763997626, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8396602985096804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.148305170072569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6720322851415953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5875949733141814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791265185636783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5399152776066354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4949309811492277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9681239083033963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9530218542333216, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7398849919532491, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.148305170072569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6258557664831903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7008530158302309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.951026091762864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31794634028894025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.672392550263868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1689415660037574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9758610552268914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5308602215062114, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.760825962593096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.148305170072569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19281802714523777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7701332364394222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.951026091762864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2331297428107821, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4949309811492277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.115539734556223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.345789438984733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.407677711575533, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38782370617036094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7205018818882167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19281802714523777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7021391881692941, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.951026091762864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2331297428107821, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4949309811492277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.537400088362089, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.407677711575533, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.849222031165017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.148305170072569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6258557664831903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7701332364394222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.478066029110677, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9141823457341209, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.507304066105581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9681239083033963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6634227681082083, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5811364949395585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.58824508749432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2395248882744988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2156646549351928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4578593518624907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.826727109798833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.390515360647305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0184169409793336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0381833133018423, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.960439763997626, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8396602985096804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.148305170072569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14430103822938117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8202882217830004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.504868012038769, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7488122140037958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4949309811492277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.115539734556223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3148787031901819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9530218542333216, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.760825962593096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3276542466251895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2395248882744988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7701332364394222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.971277635795971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2331297428107821, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8099967573034275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.115539734556223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0381833133018423, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.960439763997626, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.849222031165017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.134087630287228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6258557664831903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5150270210276271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.842875772070019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31794634028894025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.507304066105581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8884429002714809, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14826673391952117, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.872433782315926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.403504977479564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6258557664831903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32107366461824066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.205734753754167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6284221140163544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6548947306944568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5283295175078633, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6634227681082083, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8396602985096804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.148305170072569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19281802714523777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7701332364394222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.951026091762864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2331297428107821, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4949309811492277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9681239083033963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1277862242154324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9530218542333216, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.872433782315926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.344357971428855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2395248882744988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2871499229348916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.504349927157491, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.826727109798833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4003911776999427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.844827646071818, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.872433782315926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.060222210948104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6258557664831903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2871499229348916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.104846318928905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5891819856324491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5844805757172864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0973387460287127, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8396602985096804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.403504977479564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19281802714523777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7701332364394222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.8512044279979305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2331297428107821, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1307032652972526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.632205624010189, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.849222031165017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.422845641009231, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6258557664831903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5150270210276271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.833202440341203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31794634028894025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.507304066105581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9758610552268914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5308602215062114, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.760825962593096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.148305170072569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19281802714523777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7701332364394222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.861921188308904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2331297428107821, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.432790034509697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.115539734556223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2155359858886965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.407677711575533, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41985886869347244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.45496971713992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13839218426141775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19978628172167118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.251904334536854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6523112801905985, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.116886185274687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9461037606093676, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5811364949395585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.58824508749432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2395248882744988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2156646549351928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.504349927157491, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.826727109798833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8099967573034275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3432257663019977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1864451971618606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8411714654485127, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8396602985096804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.148305170072569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19281802714523777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2156646549351928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.9845809027344234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.826727109798833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4949309811492277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3432257663019977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0381833133018423, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6765893076195162, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7523963878817834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.45496971713992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19281802714523777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4624870709019604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.541948188555605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31794634028894025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3626804299985853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9758610552268914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3608230640786876, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7064188208967443, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.020077963911892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7593827960963957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19978628172167118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.251904334536854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31794634028894025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3874373613014126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3608230640786876, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0704903634269634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.58824508749432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2395248882744988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2871499229348916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.504349927157491, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5891819856324491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8099967573034275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.469936470426398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.634842397834602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5377967573082443, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4679899638245604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.134087630287228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6258557664831903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19978628172167118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.0701042041655136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6523112801905985, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8314569320751016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3608230640786876, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4679899638245604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.134087630287228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19281802714523777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19978628172167118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.2425978477634345, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31794634028894025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.507304066105581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2295700822704942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22577958717494073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22306930560860955, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7195007814768644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.148305170072569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19281802714523777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7701332364394222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.251904334536854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6523112801905985, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3626804299985853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.407677711575533, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7398849919532491, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.403504977479564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14430103822938117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0641467998287524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.951026091762864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2331297428107821, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.941983762428543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.347407977516401, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.407677711575533, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8396602985096804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.148305170072569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6574542186492278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7701332364394222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.951026091762864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9887364641288542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3650763101847487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9681239083033963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7225222998234786, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.872433782315926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.403504977479564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6258557664831903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2871499229348916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.872253023967048, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5891819856324491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5844805757172864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0973387460287127, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1200312023889858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.1582064308409326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5575977514500641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7034879327406891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.761059262958205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31794634028894025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.127039139272472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3432257663019977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9758610552268914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5308602215062114, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.760825962593096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.148305170072569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9079446779870262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7701332364394222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.951026091762864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2331297428107821, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4949309811492277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.457751250119691, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9530218542333216, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4581773494540262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.134087630287228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4949312385515969, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32107366461824066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.833202440341203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6289961475581531, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.003971609423721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6634227681082083, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.849222031165017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.403504977479564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6258557664831903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.106314103468555, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.833202440341203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7035694620504036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.507304066105581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1255792377183367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9758610552268914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.386811988400925, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7398849919532491, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.148305170072569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24417090250311033, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2871499229348916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25667249206559606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2331297428107821, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4949309811492277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.115539734556223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9216190488873997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9096629123889186, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.012532395512461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08539093363590466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2803228722785134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3712267314581235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.833202440341203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42639816442887274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.507304066105581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9758610552268914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5308602215062114, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.849222031165017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8366121617451818, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8484374207689745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32107366461824066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.833202440341203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31794634028894025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.507304066105581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0772927595604833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6634227681082083, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5811364949395585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.148305170072569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2395248882744988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7701332364394222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.863939706106655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2331297428107821, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7961300525753445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2633499576732574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0381833133018423, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9375878263462427, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5811364949395585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6217978074552035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2395248882744988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9303192608834153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.104846318928905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5891819856324491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5844805757172864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.396155517852766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1112517204091548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.434017757929376, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8396602985096804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.148305170072569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7261629728979094, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7701332364394222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.951026091762864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0749460602320404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7932319771468257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.115539734556223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6647729836170213, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.407677711575533, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.31636730317468165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.403504977479564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14430103822938117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3514920361347016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.234843724957317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6443409911914241, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5844805757172864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.115539734556223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0023182291231496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.407677711575533, enabled: true}
species:
  - id: 13
    best_fitness: 10
    last_improved: 38
    created: 38
    members: [10000, 10001, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10012, 10016, 10017, 10018, 10019, 10022, 10025, 10026, 10028, 10033, 10034, 10038, 10039, 10041, 10042, 10043, 10045]
    representative:
      id: 9995
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -6.367255708049411, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.9849781701794118, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.40235262582565734, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.81740830634184, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.262838257150948, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5215457005084215, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.5579805418924084, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.430189242141792, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.061231439291657086, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3114316422479102, enabled: true}
  - id: 35
    best_fitness: 10
    last_improved: 99
    created: 96
    members: [10003, 10011, 10014, 10015, 10027, 10030, 10031, 10032, 10035, 10036, 10037, 10044, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9941
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.849222031165017, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.134087630287228, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6258557664831903, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.32107366461824066, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -5.833202440341203, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.31794634028894025, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.507304066105581, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.9943574029387912, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6634227681082083, enabled: true}
  - id: 37
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10002, 10013, 10020, 10021, 10023, 10024, 10029]
    representative:
      id: 10002
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.1817953522579112, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.27951408769579467, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.1909702661921253, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9215965627754377, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.2906063600679565, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9553232853822133, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.940279272495377, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9929559585298875, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.4510939297072043, enabled: true}
  - id: 38
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10040]
    representative:
      id: 10040
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -6.367255708049411, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.58824508749432, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.1909702661921253, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.4708275486042492, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3065836756337277, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7771220867381792, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.5844805757172864, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6813083409601908, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9683085341075474, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.6959937588789846, enabled: true}
champion:
  fitness: 10
  generation: 5
  genome:
    id: 521
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7414255954015866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0649373203122428, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5790000407756428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5129779440916027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9789630440363586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8068414278709114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8415387942235659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.047084053381439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2437598433303583, enabled: true}
history:
  - [0, 0.5806806080228806, 0.005806806080228806, 0.057776990995419976, 0, 95, 1, 6, 10, 0]
  - [1, 9.750024223730051, 0.19861970268693682, 1.0240842994573633, 0, 141, 1, 6, 10, 0]
  - [2, 9.927769285211877, 0.5442582601866479, 1.6304395289952842, 0, 268, 1, 6, 10.01, 0.01]
  - [3, 9.985497341011078, 1.536835189096955, 2.464534889372427, 0, 361, 1, 6, 10, 0]
  - [4, 9.985497341011078, 1.3573953739795268, 1.9538416125012323, 0, 400, 1, 6, 10.02, 0.02]
  - [5, 10, 1.878894823378174, 2.2541110653188876, 0, 521, 1, 6, 10, 0]
  - [6, 10, 1.8544412460907083, 2.2259353965984894, 0, 600, 1, 6, 10, 0]
  - [7, 10, 2.2466404278066037, 2.483683474728138, 0, 700, 1, 6, 10.01, 0.01]
  - [8, 10, 2.572920733316674, 2.6942375782049623, 0, 800, 1, 6, 10, 0]
  - [9, 10, 2.7987794012782388, 2.910834612033937, 0, 900, 2, 6, 10, 0]
  - [10, 10, 2.5734799255739267, 2.3228062531657585, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 2.6224048030482727, 2.674478019974796, 0, 1100, 1, 6, 10, 0]
  - [12, 10, 2.8242600105087066, 2.903699123554277, 0, 1200, 2, 6, 10, 0]
  - [13, 10, 3.6101493496831263, 3.419759731120383, 0, 1300, 2, 6, 10, 0]
  - [14, 10, 3.643550855495958, 3.44949686271121, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 3.0617808800870283, 3.350099542564746, 0, 1500, 2, 6, 10, 0]
  - [16, 10, 3.007477916108523, 3.395986796441366, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 3.0737314225924823, 3.133207696543551, 0, 1700, 2, 6, 10, 0]
  - [18, 10, 2.779113759601249, 3.171015015915578, 0, 1800, 2, 6, 10, 0]
  - [19, 10, 2.0872674855179802, 2.7091917081651014, 0, 1900, 3, 6, 10, 0]
  - [20, 10, 3.0339949047312955, 3.2777105517906064, 0, 2000, 2, 6, 10, 0]
  - [21, 10, 2.3445655043832887, 2.958820012758202, 0, 2100, 2, 6, 10, 0]
  - [22, 10, 2.451449032323668, 2.60039719185592, 0, 2200, 2, 6, 10, 0]
  - [23, 10, 2.32894807894754, 2.528307286076306, 0, 2300, 2, 6, 10, 0]
  - [24, 10, 2.804223865747265, 3.0313762223174314, 0, 2400, 2, 6, 10, 0]
  - [25, 10, 2.8406548606318687, 2.9253404697159757, 0, 2500, 3, 6, 10, 0]
  - [26, 10, 2.226799539254726, 2.3215807806274293, 0, 2600, 4, 6, 10, 0]
  - [27, 10, 1.803908901836604, 2.364297832829546, 0, 2700, 3, 6, 10, 0]
  - [28, 10, 2.2210334457249767, 2.351239874625087, 0, 2800, 3, 6, 10, 0]
  - [29, 10, 2.167875495345198, 2.3164611295421245, 0, 2900, 3, 6, 10, 0]
  - [30, 10, 2.486014902713974, 2.639147114233811, 0, 3000, 3, 6, 10, 0]
  - [31, 10, 2.711777510121715, 2.689444949881416, 0, 3100, 2, 6, 10, 0]
  - [32, 10, 1.9585235028019443, 2.427695087361893, 0, 3200, 3, 6, 10.01, 0.01]
  - [33, 10, 3.0055355204678427, 3.2330943610845986, 0, 3378, 3, 6, 10, 0]
  - [34, 10, 2.796342815149859, 3.1488514616650787, 0, 3400, 2, 6, 10, 0]
  - [35, 10, 2.8674217905270636, 2.94609708430801, 0, 3500, 2, 6, 10, 0]
  - [36, 10, 2.6922910691876667, 3.1490632371165623, 0, 3600, 2, 6, 10.01, 0.01]
  - [37, 10, 2.6438525512541045, 3.0995691173503985, 0, 3700, 2, 6, 10, 0]
  - [38, 10, 2.4669743084548243, 2.8155896645272502, 0, 3800, 2, 6, 10, 0]
  - [39, 10, 2.9519838080087464, 3.035666196226557, 0, 3900, 3, 6, 10.01, 0.01]
  - [40, 10, 3.0916573840150066, 2.895541716628321, 0, 4000, 2, 6, 10, 0]
  - [41, 10, 3.0511244342335884, 3.1478376328369717, 0, 4100, 3, 6, 10, 0]
  - [42, 10, 2.4233474529364183, 2.883853952350497, 0, 4200, 3, 6, 10, 0]
  - [43, 10, 2.777503040482251, 3.0277297327121477, 0, 4300, 2, 6, 10, 0]
  - [44, 10, 2.2316201796387047, 2.6710082268268023, 0, 4400, 3, 6, 10, 0]
  - [45, 10, 2.2759185757042677, 2.8226565878207364, 0, 4500, 3, 6, 10, 0]
  - [46, 10, 2.792562874082988, 3.018862590334039, 0, 4600, 3, 6, 10, 0]
  - [47, 10, 2.5907863798410062, 2.923134108375944, 0, 4700, 4, 6, 10, 0]
  - [48, 10, 2.665636713990231, 2.8225079173503755, 0, 4800, 3, 6, 10, 0]
  - [49, 10, 2.450615013709049, 2.837319888994425, 0, 4900, 3, 6, 10, 0]
  - [50, 10, 3.051562134497335, 3.245022270487892, 0, 5000, 4, 6, 10.01, 0.01]
  - [51, 10, 2.744559490837574, 3.2810308122357807, 0, 5100, 3, 6, 10.05, 0.05]
  - [52, 10, 2.4296710945709368, 2.9200797460425014, 0, 5200, 4, 6, 10.05, 0.07]
  - [53, 10, 2.602561900515087, 3.0942618112531686, 0, 5300, 4, 6, 10.13, 0.09]
  - [54, 10, 2.8621641344233164, 3.284659564892945, 0, 5400, 4, 6, 9.98, 0.02]
  - [55, 10, 2.471206033133018, 2.335901091694627, 0, 5500, 3, 6, 9.61, 0.03]
  - [56, 10, 2.8224681159443126, 2.8312402782254376, 0, 5600, 2, 6, 9.4, 0.02]
  - [57, 10, 2.7281621913527374, 2.9301567002891318, 0, 5700, 3, 6, 9.62, 0]
  - [58, 10, 2.563105640590759, 2.352328544908082, 0, 5800, 3, 6, 9.28, 0]
  - [59, 10, 2.304307600597732, 2.489481933931769, 0, 5900, 4, 6, 9.23, 0]
  - [60, 10, 3.3664666188627637, 3.413363159172135, 0, 6000, 1, 6, 9.74, 0]
  - [61, 10, 3.1410584197114373, 3.3278503007800553, 0, 6100, 1, 6, 10, 0]
  - [62, 10, 3.3716502171700156, 3.360846483355909, 0, 6200, 1, 6, 10, 0]
  - [63, 10, 3.1208559597589893, 3.1760306283772692, 0, 6300, 1, 6, 10, 0]
  - [64, 10, 2.9195308122561623, 3.05700574741112, 0, 6400, 1, 6, 10, 0]
  - [65, 10, 2.6109423668787235, 2.851567402929719, 0, 6500, 1, 6, 10, 0]
  - [66, 10, 2.3361241130051607, 2.6899699632748075, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 2.49173132418787, 2.979715765792724, 0, 6700, 1, 6, 10, 0]
  - [68, 10, 3.1054627981025957, 3.1447452368058695, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 3.3052896201047064, 3.286959190468816, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 2.992526048921434, 3.178178199382058, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 2.8099290002286774, 3.2123793541136014, 0, 7100, 1, 6, 10, 0]
  - [72, 10, 2.709046328298243, 3.076541429702362, 0, 7200, 1, 6, 10, 0]
  - [73, 10, 2.741888686768541, 2.8427833310136412, 0, 7300, 1, 6, 10, 0]
  - [74, 10, 2.282942157146617, 2.5004284968041794, 0, 7400, 1, 6, 10, 0]
  - [75, 10, 2.8855041156691486, 2.812152196399668, 0, 7500, 2, 6, 10, 0]
  - [76, 10, 2.0680803934571514, 2.4742174856718, 0, 7600, 1, 6, 10, 0]
  - [77, 10, 2.4730738001724037, 2.9161541726018436, 0, 7700, 2, 6, 10, 0]
  - [78, 10, 2.513919531987672, 2.726630518459826, 0, 7800, 2, 6, 10, 0]
  - [79, 10, 2.777627546302167, 2.7814504305864842, 0, 7900, 1, 6, 10, 0]
  - [80, 10, 2.6892637315923444, 2.7000612242702466, 0, 8000, 3, 6, 10, 0]
  - [81, 10, 1.8163421663953911, 2.248299452868782, 0, 8100, 2, 6, 10.01, 0.01]
  - [82, 10, 2.0696473449844275, 2.293685604414191, 0, 8200, 3, 6, 10.03, 0.04]
  - [83, 10, 1.9288907354317235, 2.1311197138606213, 0, 8300, 1, 6, 10.36, 0.34]
  - [84, 10, 2.353140977591023, 2.473259683865383, 0, 8400, 3, 6, 10.31, 0.4]
  - [85, 10, 2.2226537356307294, 2.559570836406404, 0, 8500, 2, 6, 9.67, 0.15]
  - [86, 10, 2.398432856437941, 2.741523825378181, 0, 8600, 1, 6, 9.42, 0.07]
  - [87, 10, 2.4909723425465566, 2.8141539061771694, 0, 8700, 1, 6, 9.55, 0.05]
  - [88, 10, 2.9040827928500716, 2.9074754551671984, 0, 8800, 1, 6, 9.31, 0]
  - [89, 10, 2.527300047276422, 2.6976868682750283, 0, 8900, 1, 6, 9.31, 0]
  - [90, 10, 2.3109154711153734, 2.477057268495175, 0, 9000, 1, 6, 9.45, 0]
  - [91, 10, 2.4699746240818987, 2.661178321171552, 0, 9100, 1, 6, 9.41, 0]
  - [92, 10, 2.3704636639960004, 2.2929013359263517, 0, 9200, 2, 6, 9.4, 0]
  - [93, 10, 2.4509790640295286, 2.4372793360910916, 0, 9300, 2, 6, 9.83, 0]
  - [94, 10, 2.7991670902204957, 2.74628536948062, 0, 9400, 3, 6, 9.93, 0]
  - [95, 10, 1.9935519545553908, 2.2997977226767636, 0, 9500, 3, 6, 10, 0]
  - [96, 10, 2.315968191730951, 2.3381912439905665, 0, 9600, 3, 6, 10, 0]
  - [97, 10, 2.4236935775513, 2.3510291250716597, 0, 9700, 2, 6, 10, 0]
  - [98, 10, 2.0740832690312168, 2.3405546133136528, 0, 9800, 3, 6, 10, 0]
  - [99, 10, 2.320413004011943, 2.6258443603912287, 0, 9900, 2, 6, 10, 0]
# checksum 91e5d8e4677d1847
