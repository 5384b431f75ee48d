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

rng: 3732972325846690505 11514275077534971476 13958064491167766430 4334803975525565679 2110669340491900381 13499476716953441738 5249496054844411468 15713374597780669593 11200175150975616594 11822451167381320212 6894240768617466504 4541096689623811879 1766853550413462613 6725166657278543585 4828715013984386277 14882482423332056632 12056132176871342145 8462972783681605151 9521437574499767277 578469891294804656 14252345156600740386 4349346633910594121 14671885830684780372 14139944596552432008 16390667962702425398 2932491672773012310 12976903029481777836 17428685720705028408 239488284703213059 2469405810725376609 16305742232424284377 15333253823076546783 13516416468173087007 6027573709283032528 14378674732337191630 3972858314355325140 12903852121385313743 9363636929022814184 5272649519852075785 7380291682729282433 14887789672790816748 11237559348582447448 2825123309068235778 14571042972746261589 16605699301778720497 13880843245780873376 12246681045638718380 6988685328150225481 9311375389258599303 17890464359179317805 8376474481298296652 3596620039181673626 14241680793484354234 7595969321962295270 384693469933887219 9510552796832893108 11745058486001229613 1112926297293474807 10627617953018569394 7463465139308897039 12426732863545937653 11086775086279020661 7805677243892000282 5872093605769070276 2592970321891019969 12284975992428178485 15452884788654566617 17970853511193029730 4077365488475753081 8490947665116989892 1259031111434275094 9597658716998902493 13709507241491801162 8454720741851689645 10475564963840522815 12338876326903174479 8856092440974146661 8008103323059853911 8795309830247611572 15094296884368390442 7465097155862874337 6082312763959081581 10329342389475290825 7826221829355378859 4994482309207728143 6205064801800881837 5531970172424353596 13539123985532405578 9352848136528689097 6765715509935174088 10721830529869964786 15426405296272722876 9151405534806984219 9097813859070167195 3848842158532917140 6789725073846263737 14732861774606385741 3518541860659420549 1651003165708881545 3191019583890854087 12619464372638054928 3414591621068107368 15500449713108191068 14488725869915506634 5297955709662387774 6389663450698691513 1919183869069306282 3703053060631796105 7181955722491884690 1709922920077192245 10671780792509770953 7341794730467896361 15962551471780635398 9873883737496702573 18056403790327885691 16811990673853219408 4688648988755757184 1508738867274035456 18306599971419342684 7550674233619284879 13398226011103827857 2016646721934179084 16845401950491659806 8254979783174939807 7341574533501790351 11695244074585874775 11861200454494342461 16315053280321921653 5604275417099010330 9356858885098031407 11291343792787788289 12948438878325861030 352183137235857859 5821854121903836124 7602088598520301752 17803693744754273403 7770385288996793003 18413426551038245265 6620233168339297737 10150920688066158570 8472207823156276210 1043797563729047221 2099504601322552429 8639838972108052655 10525829244403036507 11955152931610541069 17536093716991223963 10523981789176553199 14703138679421494758 14040898450472711589 1792442874386541546 8093041800813979897 10181379746316156675 3050932040118989057 9415765021403469598 7613896791169895151 8229619309831257304 10800384267613625685 14072747524726621582 3446385897045151381 11652206553434838875 14107789007826629359 3022800393928092745 3227131445756290128 3587171819673993479 491267851383557980 15736949280017273279 3593298110137101038 1041794844892111334 8586519487646097229 144429574332678205 16664456497383821764 9874224684364764639 10869148599007582520 1073802516750325734 5962121710259494762 3308895932443354530 13422370551182985815 2404492116721827828 16975727842817176114 8041946003138081044 10927304287249348695 15187932765965059962 11402619501571260033 8181029195323146442 13948968687134306219 11942718103222044680 5003469363947225045 3131861596441233921 5832645504957670873 8514073717142667163 16002966004324186393 3646875252505235179 4356865516681839147 12135314034601090083 2300168429710133951 7514094652370051765 4602014941418653917 13024521083794102858 413145067116799601 11940952964781784945 6921176783097146851 5307458301425430684 10008702311292564740 460225727434631836 5476505446073914131 8508492639799752584 16641481119986048840 7992010629257551205 177264249828365082 16837785608492157344 1572808951953250241 15822999398830248779 2138020467214038437 5482933325183615115 2938452495606936773 7261976726233762590 5880496445339605622 15081990006803375590 6021816965902810469 8883136397424286131 9407816590787835819 39085929035699444 12227788544597252808 12405140394346771270 16240383806277829208 1710832022491975954 8693252975229427709 17125474618300172703 9319597727088081859 14120085527338823800 17399091048951497023 11081700517624356639 10427908595076421190 15111374533099562226 9443365257134172658 11409123099147431824 9487179290487209897 1719104945231209865 788468062732168238 18050885989930084374 45993910413219203 8873136389706562838 4994221058286737750 4185646749613492983 643283659956141487 11073793741595534931 12228733546921838765 2054741886523735705 10229908787278089300 17621421062853496738 4847710038342086901 14157156281814190391 2416095198150586676 17000039514452357426 1673833015359763477 762208952264504308 16767272505498038718 2977383442438276574 9250309801247211078 7242758331538717643 594431214870097489 16641338816876816753 13654884171019141386 13070311705358949073 11707752650951041056 9681624112932908424 17189235779675057826 12462498244758533367 6124474965697962204 2398614636357937536 4794316324666785597 1484554543040716475 5444038511868647872 18307227216015918040 4206302508813505471 3371658477432907310 12159707813566612369 9856349756194204231 11834437734204468045 5054832138219435876 9598449881392097009 12611712346139050355 7017500559794222849 3409406703306414268 3817043477055636192 11594098301890880285 11957966096475563910 16334187249374460680 11652076892352804218 6481013851719139769 1231934977728092807 9598511506033665968 6130938518624404499 2015071630820113460 14699427083797378284 15548396929828495399 11081155829697047838 17934136267707132990 13956634592124989829 9594591882106401622 13274519746599853911 6270661913728804885 2319571260545384307 7800965487561130027 2391598458203854631 4377141520837960053 14131236683370993764 13421130572889202351 5043009712960909369 573122651541817214 11385117007200863842 185
next_genome_id: 10100
next_species_id: 203
threshold: 6
innovations:
  next_node: 17
  next_innovation: 36
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 14, 30], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [3, 16, 34], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 12, 26], [4, 13, 28], [4, 15, 32], [9, 7, 21], [10, 5, 23], [11, 7, 25], [12, 6, 27], [13, 5, 29], [14, 5, 31], [15, 8, 33], [16, 8, 35]]
  splits: [[1, 5, 10], [1, 7, 9], [2, 5, 14], [3, 7, 11], [3, 8, 16], [4, 5, 13], [4, 6, 12], [4, 8, 15]]
genomes:
  - id: 10000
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.423602033065293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7604469645829224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6523809542408885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48270579429180893, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.344786787716896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6396803145157879, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.201272580352075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7027906991482302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17760729919430734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21980897467733151, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49273496855060295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 6.829822397638979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19640156607701642, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.258804862669776, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7913131013249906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.423602033065293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5533644552196844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8659688260573124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10619984436071767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4791453434332539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6242637922686076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06527051260735717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1032864589888092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7027906991482302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06050949940533634, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8700897119474746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.926629182453383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7548123023534763, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09770734129351766, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1219604927883493, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 6.829822397638979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1699947860567472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7614196998116136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9653256492319358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12176196476131307, enabled: true}
  - id: 10002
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.423602033065293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.767385536275521, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2186243685648197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47473601978201074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6242637922686076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4389911047919507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0876163105141978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7027906991482302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5997269127786952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8700897119474746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22041995953043447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49273496855060295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 6.877280903074703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1699947860567472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7614196998116136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.050406132512081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 10003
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.423602033065293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7604469645829224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8659688260573124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2959710773227244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6291312550533257, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.061362809249077443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02647487397832382, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5101269532674894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7027906991482302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25593521115245343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8700897119474746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20026134275451846, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8347460495627999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 7.899271195040269, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3236102872673636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3473851672663306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5360607081763209, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 10004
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3817472147886203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7799483794705782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8659688260573124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10619984436071767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6242637922686076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33466455914840076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7927557348573684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6440111836167306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06050949940533634, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1616838686775033, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8347460495627999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9943406421985008, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 7.343505409388798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3236102872673636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7614196998116136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7913131013249906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236346163341226, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7480820164494881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7604469645829224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1132062968205971, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31005312537267976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6242637922686076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5119231889334106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7729861131658136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7027906991482302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7987325631397182, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2829922500699933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1299737960399786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 6.829822397638979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.620364650155074, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7614196998116136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3953392924445942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 10006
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.423602033065293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.767385536275521, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8659688260573124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7401663737372854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.1152635624744605, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4065850019907612, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7927557348573684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7027906991482302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41398452171998745, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8700897119474746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2968828891745363, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49273496855060295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 6.829822397638979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3236102872673636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7614196998116136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9653256492319358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 10007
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.423602033065293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7604469645829224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6523809542408885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48270579429180893, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6641237594016818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4065850019907612, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.201272580352075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7027906991482302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.287132921358325, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8700897119474746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.503564668793459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 6.503128447176337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3236102872673636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.056118584788766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7913131013249906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 10008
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9854519606925205, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7604469645829224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6523809542408885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48270579429180893, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.344786787716896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2934238771935265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6829305225152749, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.874862865292936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17760729919430734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21980897467733151, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49273496855060295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9805307595644169, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 6.829822397638979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19640156607701642, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.258804862669776, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20193474940804657, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 10009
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3512917877029689, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.767385536275521, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8659688260573124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8066130617782521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6242637922686076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15485710889728704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0876163105141978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7027906991482302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5997269127786952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8700897119474746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4589126048538322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09878019311835218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.079765084954938, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3236102872673636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.056118584788766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0961474695498163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2234189941716105, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.423602033065293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5995724478024926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23618632971151943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10619984436071767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1984208946379293, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6641237594016818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4065850019907612, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2297603509268713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9580091211025517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42320655277173813, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8700897119474746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8347460495627999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9258154360374845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 7.899271195040269, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6685915789500236, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2464548308243413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7913131013249906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.34966518934234414, enabled: true}
  - id: 10011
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.423602033065293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7604469645829224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8659688260573124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10619984436071767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6641237594016818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.023985052748815294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3503245321800415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9799118345502451, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06050949940533634, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8700897119474746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.319236864920975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8347460495627999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2689344740409336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 8, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3236102872673636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.056118584788766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7913131013249906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.423602033065293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7604469645829224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6523809542408885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48270579429180893, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.011284411660084925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.344786787716896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5196198615002958, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6290452257404853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7027906991482302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42320655277173813, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21980897467733151, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1919640932235833, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8347460495627999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 6.829822397638979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19640156607701642, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.258804862669776, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7913131013249906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 10013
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.423602033065293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7604469645829224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05532275934057851, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10619984436071767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6242637922686076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06527051260735717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0876163105141978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2404373594559679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42320655277173813, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8700897119474746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49273496855060295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 7.899271195040269, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3236102872673636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7614196998116136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7913131013249906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 10014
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.423602033065293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7604469645829224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8659688260573124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10619984436071767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4308128138801925, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06527051260735717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4512704770441274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7027906991482302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06050949940533634, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8700897119474746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5902596808670694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1731543925424077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 6.829822397638979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1699947860567472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9326524981766993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8489956380539705, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 10015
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.423602033065293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.767385536275521, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8659688260573124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10619984436071767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9029017958885888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4065850019907612, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.676133199909643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6308203327882278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5997269127786952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8700897119474746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.41861028210017437, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.954133355539659, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.20948189487243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.056118584788766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9653256492319358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.423602033065293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.287699426362523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8659688260573124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7685906754197513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6641237594016818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4065850019907612, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0876163105141978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7027906991482302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42320655277173813, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49886659365630387, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.291100161405734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7588139880890452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9044720022628687, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 7.899271195040269, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3236102872673636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.056118584788766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7913131013249906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42737185681066703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7604469645829224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6523809542408885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47473601978201074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6242637922686076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6396803145157879, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0876163105141978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8316744967181585, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17760729919430734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21980897467733151, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.049179815539783234, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7768644336478123, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0837436463642676, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 6.829822397638979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3236102872673636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.644272214277006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.229883337176139, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 10018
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4676743409377524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7604469645829224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6523809542408885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2901358676238486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.344786787716896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6396803145157879, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.201272580352075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7027906991482302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42320655277173813, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8700897119474746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49273496855060295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 7.899271195040269, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19640156607701642, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.056118584788766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5466231681835032, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9602171584126156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2130121339208637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.8196879517609625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0754180073693291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4693260966752593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37934488391503596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1223518278604003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6796330606518779, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.419085225672799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6687698816023939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08197165556098002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1474651121162838, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3817249338598889, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.003004029791855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6153688515960088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.407023802269049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.646791991506647, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.415608125397289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.295012245685053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.7739377341709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0754180073693291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4442940044964433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2832001164169244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4771936954032704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1223518278604003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8592395328383395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.419085225672799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7216855570690016, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4162087114221982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08197165556098002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.189177120517225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3817249338598889, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.003004029791855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6153688515960088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5870742670586597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.481123665250909, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0406284968111557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16327080734986643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.2246981643175525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0149282109010425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0768702055738721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7245890218318748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1223518278604003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5815727026212388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.280459452282399, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0915461154568598, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5095072211375529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8916641034501627, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.466276638143016, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5247125558435035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3027546744217263, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7518107520483589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34525556811080826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.646791991506647, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9602171584126156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2820382385454563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.8196879517609625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6233097488778694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4693260966752593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.57734498122522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0883949813210574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0985177852137236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8867607190272009, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6687698816023939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08197165556098002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1474651121162838, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3817249338598889, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.085422070973754, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6153688515960088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.407023802269049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.646791991506647, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7592931233180424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16327080734986643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.0424927898398275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0149282109010425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0768702055738721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7245890218318748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1223518278604003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5747899980995657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05738944429257867, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8512370616944287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4162087114221982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5274429207021307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.259330398411148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5876219991090523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5599788397095856, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7518107520483589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7216389451131735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3690700864538932, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.415608125397289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.295012245685053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.8196879517609625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0149282109010425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3107663209334415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4771936954032704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3751230431293962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.419085225672799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.367950072848361, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2597207814550939, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.894134206577795, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.009960438296550952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41031164910453893, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8071314970673742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5870742670586597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9408464771165288, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9602171584126156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5714143972993678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.558125030909432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0754180073693291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2715009507979046, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4771936954032704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31191866821379355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.27317204259407, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8512370616944287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6687698816023939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08197165556098002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.99600119183519, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3817249338598889, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8883086245572946, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8071314970673742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3345004271720298, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.646791991506647, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7929509291851473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16327080734986643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.0424927898398275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.074359782361295, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.062045195258494584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4397538874698429, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4771936954032704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.062883673375696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14339864516898382, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2946751502295983, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.186703065523758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7637671767281787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1495725906592795, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.121725400247165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5876219991090523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5599788397095856, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8071314970673742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7216389451131735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.426768494203909, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4670087581347735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9567494931912266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.8196879517609625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0754180073693291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2832001164169244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39518208125108145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1223518278604003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6796330606518779, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.419085225672799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.366611704512711, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4162087114221982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08197165556098002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.14522430372871, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3817249338598889, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7459403678183962, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6153688515960088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.407023802269049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.481123665250909, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.516056809418847, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14386242059157162, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.3455162996255945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0149282109010425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.062045195258494584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0768702055738721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09584446101089206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29729945727340007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05738944429257867, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3533320705788847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42807619730374524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8799520682380597, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8132753174219858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.981367406176209, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5876219991090523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6458681702997415, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8071314970673742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7216389451131735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9408464771165288, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2826167420157057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5644480177067424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.2246981643175525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0149282109010425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0674432208835845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7245890218318748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5520471998328325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8190734507316374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8512370616944287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42807619730374524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.418648004703391, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8916641034501627, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.259330398411148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5746290883811263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19665590665279856, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8071314970673742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34525556811080826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.646791991506647, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7623458447783724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2130121339208637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.0424927898398275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0149282109010425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.39640107244786893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4962536926965009, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4771936954032704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4986725131461718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0135237386047602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05738944429257867, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.419085225672799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.186703065523758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7637671767281787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08197165556098002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.596308381553129, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5876219991090523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.003004029791855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6153688515960088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.407023802269049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.646791991506647, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0406284968111557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16327080734986643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.2246981643175525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.112281609787073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0768702055738721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7245890218318748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1223518278604003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.280459452282399, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8512370616944287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4162087114221982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7438597444225501, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08535261210119915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9904754361023373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3027546744217263, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4635871762554859, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34525556811080826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4992333684332912, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0406284968111557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16327080734986643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.674819253810102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0149282109010425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.43657872417281185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7245890218318748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5168702549029767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.280459452282399, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8512370616944287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8501422234528004, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6120755863051438, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.402368394742901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5746290883811263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3027546744217263, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7518107520483589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3345004271720298, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.646791991506647, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9602171584126156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.593857864530722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.8196879517609625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0754180073693291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2832001164169244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4771936954032704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5804973818456893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9317025188034992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.162807137857533, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1904924591321073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.518147257966807, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4162087114221982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08197165556098002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1474651121162838, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17397997848393748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.003004029791855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6153688515960088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5870742670586597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.646791991506647, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4824010498120463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.295012245685053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.8196879517609625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0754180073693291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4442940044964433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2832001164169244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4771936954032704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.958604097519475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5035404125018924, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10369650434467514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.419085225672799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4162087114221982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08197165556098002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.189177120517225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3817249338598889, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.003004029791855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6153688515960088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5870742670586597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.481123665250909, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0406284968111557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16327080734986643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.2246981643175525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29788116430741063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.01987780335084441, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0768702055738721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.989925643986445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3321320521866575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1398838688365758, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8512370616944287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2026627609132639, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9102587401444348, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.259330398411148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5746290883811263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5784381759528258, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7518107520483589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.010815424672768859, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.592323083734483, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.415608125397289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.295012245685053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.713490397748838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0754180073693291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2832001164169244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37934488391503596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40334211321772817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7841042647817766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.280459452282399, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4007516608131985, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6687698816023939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08197165556098002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.870267026526024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3817249338598889, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.003004029791855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6153688515960088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4400544331494403, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.481123665250909, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.415608125397289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.295012245685053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.141295772225655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8985358732291733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2832001164169244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4771936954032704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1223518278604003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8877788603364138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.419085225672799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2703271343752386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08197165556098002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925674107204326, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3817249338598889, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.003004029791855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1729088362105333, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5870742670586597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.481123665250909, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9602171584126156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04477009151434588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.8196879517609625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0754180073693291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.27044424716729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7245890218318748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7872971575609493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.280459452282399, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1733262827097732, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6687698816023939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8916641034501627, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.259330398411148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5746290883811263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.003004029791855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7518107520483589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.407023802269049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.646791991506647, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9387876780900313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6105455615518623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13115124822257873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.925443735977902, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.171666531718466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1341490821900218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.194873454951321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.019985053585940493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.215869397574155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.366471566142953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.90974474405298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29953191020322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5243997549301949, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.0934850099615634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7810238011182273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.53294398528008, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9481294420363975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5208922225848649, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1541662456027693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2488885209547647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555101397938331, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.709596513384822, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4753111241789725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2617702220659495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26215288471601245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0376944332279296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22096170478113575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.250372076882026, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7810238011182273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2146394144618469, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.86685768784486, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5208922225848649, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4999978445663479, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2488885209547647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.408222321630093, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7483191429165508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1292034579683636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.194873454951321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.98857901588945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8844267778043964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.90974474405298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29953191020322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.004342069107349356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7810238011182273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9509938753214691, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9481294420363975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5208922225848649, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1541662456027693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2488885209547647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555101397938331, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9076407004752187, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1801359569233023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7758916733820893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4323375334569868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.215869397574155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.019482209519037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0709528036951121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3306627877058259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0602547488095673, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6858024502007973, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09172421215201798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.2295552056164425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.420477216584279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6054438631478487, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.826446687641665, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1550309974614825, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1801359569233023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44626122987102756, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6341472191288131, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1241680747495413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46375843215117213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0580941684348635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.725105464535802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6105455615518623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3864867251377757, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10069863604145876, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.371027097485469, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2089695386406213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.925443735977902, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0558656384186658, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3913739702042507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9387876780900313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9121757008272301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2348419294660964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6195724430419554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.374338757799411, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.91531492609715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1801359569233023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4753111241789725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09051886748397253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5534571829798498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4759115596458434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0709528036951121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45315638934733804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4958595964745979, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0675077819575192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.843225673906826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4999978445663479, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14820905532376405, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.711813997298167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.709596513384822, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7483191429165508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6837183268099336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.42439980384410986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08765669996117964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.019482209519037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7933220315353278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17981243933265856, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1599866709510787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4355844702945971, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5424430075815548, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.2295552056164425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12833252158580058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.91531492609715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.991784444053865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.709596513384822, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3026592618085386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7860603019897836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5882589416725896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9345240316863117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5604708201346589, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1655116754455879, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9380301309721935, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2089695386406213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3029786374653568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2721156476336681, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3184002162803992, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.748211133057721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7860603019897836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6421986708565919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9890876448680959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6745156754933919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9159548931602426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0850203420997382, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6854066857385419, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.723466323273783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3448977919183421, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.015981997466197356, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5295895656804819, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7519331195962906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3184002162803992, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7483191429165508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1341490821900218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.194873454951321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2789435482245279, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.215869397574155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6745156754933919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29953191020322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9640061089909765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7810238011182273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.45711779309394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5208922225848649, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8254232972993609, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13101110827351842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555101397938331, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3184002162803992, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7483191429165508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1341490821900218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.194873454951321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.759182345879994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.027355976760016942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7822857755893301, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.839971338608753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.90974474405298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09172421215201798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9481294420363975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5208922225848649, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3493371825900793, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2488885209547647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.709596513384822, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3026592618085386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7860603019897836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18239916825669122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7742571584319217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2345068885967272, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.723466323273783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49976365486514274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4602257273933529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3029786374653568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7519331195962906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.60287443861007, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4844841792656478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.748211133057721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7860603019897836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0394427328932063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6874870903595913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4035788372531397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.10448439101069, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8474402136699157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8968428745656727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.723466323273783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11244730612431528, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2184230323905187, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3184002162803992, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8154286331945655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.748211133057721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04176347704173672, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.188060818054472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9733990988993668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9640061089909765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3008529301605132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.723466323273783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8183201020069536, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2382741000997448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5295895656804819, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555101397938331, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3184002162803992, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1801359569233023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.287996228946575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.603830739422774, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9387876780900313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0709528036951121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.148090985959362, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.844451313354577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09172421215201798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1232292891457536, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08411569154558307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9780240000701075, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8167137991801527, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.915031492202202, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1801359569233023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.685790291005535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7860603019897836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.916925944721107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6105455615518623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6728533350194568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2041163375029416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5115790544379193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.33906398141029, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4862442523725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4036897702813795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.029048747912594708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7860603019897836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4653952638669187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8112811670390963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6728533350194568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43164452165267453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23739766018643768, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.723466323273783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10408419538032232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9319676899710164, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7519331195962906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.872519362928783, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1801359569233023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3000591881244246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.019633557583143668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.019482209519037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40806981287433125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29953191020322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.13900332996947, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8162636248070719, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09172421215201798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.2295552056164425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.018443623998299685, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2089695386406213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1647848521157838, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6462976604600519, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.49249573962809745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9387876780900313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6105455615518623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8325801993793593, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13115124822257873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.925443735977902, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9224549525760818, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7483191429165508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9875207770217505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9033779736318666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6823325374448798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6785563386305351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.215869397574155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.019482209519037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8165931118172812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29953191020322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7544692082593558, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7230669289007592, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7543628856427606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.2295552056164425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5208922225848649, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5327177516571834, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2488885209547647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.991784444053865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0869240060656775, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2641739352751094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.287996228946575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2617702220659495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.215869397574155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.019482209519037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7933220315353278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29953191020322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17981243933265856, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3734115864416968, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.01580922127144535, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5208922225848649, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12833252158580058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.91531492609715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.991784444053865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7068940856874318, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7483191429165508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1341490821900218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46414356827594716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.215869397574155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.366471566142953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7933220315353278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29953191020322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9640061089909765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.6745740817932253, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4630899032865252, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5744672153317256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9481294420363975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5208922225848649, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2645623003964053, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.016386298999695237, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6467242117110472, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.748211133057721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7860603019897836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1247772602299806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4035788372531397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4422005776520148, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04871975959550823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.723466323273783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2089695386406213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5295895656804819, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3184002162803992, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0939204674776986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8851221768414121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2617702220659495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6413378710125841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.215869397574155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.019482209519037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.518466975496614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29953191020322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7544692082593558, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7810238011182273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.717316938327075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.583482259048125, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5208922225848649, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4999978445663479, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2488885209547647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555101397938331, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.709596513384822, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9387876780900313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6105455615518623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.529615174266768, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1618511957037057, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.534392724478201, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.925443735977902, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.871437748325337, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6436372249214015, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7860603019897836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9689093739369117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4035788372531397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.868593812540521, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1425691477088182, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.723466323273783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2089695386406213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5295895656804819, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7862934482652264, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.757338132103678, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9034603629235622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7860603019897836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0709528036951121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9902788232070088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17981243933265856, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6728533350194568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20209058828400717, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09172421215201798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.031603051433499035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9780240000701075, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.481962413704741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6021660376978994, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7860603019897836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4984569471980773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18239916825669122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4422575808731701, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0453012784335094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.723466323273783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3448977919183421, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4602257273933529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9319676899710164, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.625377089600769, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.287996228946575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7970443344275548, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.215869397574155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.366471566142953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7933220315353278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3456530760841987, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1388881540336195, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7810238011182273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.175728236330676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.904346815292777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5208922225848649, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1541662456027693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2488885209547647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555101397938331, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.709596513384822, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.471971835355954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.287996228946575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6892284621077966, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5745164035466789, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9387876780900313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6596298205952279, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17981243933265856, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4355844702945971, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9265137782272532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.91531492609715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1801359569233023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20236481067193934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.326851601710113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5811303005344054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.432532833975911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.6503748288385407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.90974474405298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23506237195139662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.079295494474208, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6728533350194568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7810238011182273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9481294420363975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2331528082059693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5536460377139358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3184002162803992, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1801359569233023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6105895148013702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18572968136843637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6936490543907123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1154533270359575, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16781862299693318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4557446043511667, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1483844366380713, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.33906398141029, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10254164184882775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2089695386406213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6965476119631702, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3184002162803992, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7483191429165508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.098812152928326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.748211133057721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0530541675299268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4035788372531397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29953191020322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7967056061795309, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8602933124043617, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.830784499620756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.723466323273783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5208922225848649, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1541662456027693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2488885209547647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555101397938331, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3479012305832834, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1109208067636374, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.287996228946575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9061503076212025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9387876780900313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6105455615518623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5589292913619324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.087429869858209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4355844702945971, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13115124822257873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12833252158580058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1677011045789158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1801359569233023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8658109514182729, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6563250133804701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18239916825669122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3393435968486984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0371206854463857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0453012784335094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.780781942675243, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6131271252345677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4602257273933529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.21699455017234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3184002162803992, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5822594496850213, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.166735011741256, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.019482209519037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8220394186051287, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3605093590769441, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8931168379644093, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4377959734949082, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.859992126857033, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5208922225848649, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.02365897048893084, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2488885209547647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0937637996028284, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.709596513384822, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.36685632455469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.166735011741256, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.005934961787938453, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.35195625840304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1923332705146175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6220370871497645, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7742571584319217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0453012784335094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49976365486514274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4602257273933529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3029786374653568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.748211133057721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3117210798676222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4035788372531397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.064402721668152, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38692847147013526, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.540376350096198, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2089695386406213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5295895656804819, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.43664177847817, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5163955345418594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1855926477526575, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9387876780900313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7933220315353278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17981243933265856, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.810681101168159, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8160761024796641, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12833252158580058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44091378859036057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9188420500205585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8087044315614367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2275823127829668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6728533350194568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09172421215201798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2089695386406213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.922925629714671, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5887369351869203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2800670163600461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4973985564776586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18239916825669122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9547951863367969, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0453012784335094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.30778305567599773, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4602257273933529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.925443735977902, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0359060000742604, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.287996228946575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9010244479528384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7860603019897836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10513398374782801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9387876780900313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7300132564073785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.630495987517974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04817885664202742, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.723466323273783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6286967714789972, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2089695386406213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.91531492609715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5603906913838563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7860603019897836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6745156754933919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.335878627389374, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.723466323273783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2089695386406213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8707555902750113, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3184002162803992, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5234568716683299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8318432432604395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3692763603457065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.177946043473683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3583542343029298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2390085679774065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.35365551631441494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8820963853283812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45345772174101684, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7459106877360714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.240398855209123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6086455853704166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.413057544967421, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5234568716683299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6502732056110332, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8318432432604395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7976426431059849, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4098169378698446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.761867711985875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17947589379607787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2390085679774065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3293532632243266, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22004724042010348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.997196533710002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.446289230248507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2951673230629559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5240700910041166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.692675146674785, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9125060165259811, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.413057544967421, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2120340205846296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8318432432604395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2928952534606128, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8702131747903012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17947589379607787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2390085679774065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0529515520470512, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22004724042010348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8820963853283812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.892449622546899, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2951673230629559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6634244190738399, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.692675146674785, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2279940294418754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0239746178950866, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6818913510017168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14870488394584347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8318432432604395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3692763603457065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8091148924499326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3219208649479497, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2471789265930777, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0986278734769994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4730511017690813, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6515212041866211, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.477873228390402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.00430867380595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.717866036046705, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1168794670601994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5497580663056394, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.09490700070544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0692435863784788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8318432432604395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07926052527755023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.038336276616733556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.01294893409021669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45553472731335204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.729393431273589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2390085679774065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22004724042010348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8820963853283812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.42710639026607367, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7399228812888652, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.692675146674785, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5283007696318451, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0239746178950866, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5234568716683299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9832642750818602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8318432432604395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.334173692840052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4302569813274928, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8091148924499326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.415842227081644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2471789265930777, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0986278734769994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.814912360864242, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.32274664447303125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.00430867380595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.717866036046705, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1168794670601994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9048071900222125, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7819641124670689, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2377731580102752, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8318432432604395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5423173460531125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.177946043473683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3583542343029298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.053053999912806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.35365551631441494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8820963853283812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8908074839999964, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7459106877360714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.240398855209123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8244384664524291, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0239746178950866, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2120340205846296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.347312734307558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8318432432604395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03164904303598054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8091148924499326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.177946043473683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.685765723926997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4399161291914975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4946407399435742, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3629899113035888, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8723324082389532, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.00430867380595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.717866036046705, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1168794670601994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0239746178950866, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2120340205846296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8318432432604395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07926052527755023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3096452119228351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8427621902425042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.729393431273589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2390085679774065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22004724042010348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8820963853283812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.020371345182582, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5136676457554178, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7399228812888652, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.258006550989063, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9125060165259811, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0239746178950866, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.790597391721535, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.388941681242955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07926052527755023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3096452119228351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.177946043473683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.729393431273589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2390085679774065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.005123559782746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22004724042010348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7906866231075249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2125387607350115, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -8, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5632463348709671, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.007730350451691, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3808613064933677, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5709676354667765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.01023238101038, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.625437996037872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6502732056110332, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8318432432604395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3692763603457065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.838522659144258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3583542343029298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3768051925421536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.20171060459564352, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8383040185948158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.079207028457892, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.00430867380595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.717866036046705, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1168794670601994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5497580663056394, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5234568716683299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3650563849518678, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3692763603457065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2635439756218916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.177946043473683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3583542343029298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2390085679774065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08792708916415265, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8820963853283812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8552285274185808, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7459106877360714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.240398855209123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4983833783476856, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4716477964830683, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5234568716683299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3737533578289438, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7564388964163706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3692763603457065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2374735216850512, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.177946043473683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.166842810547624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9633866127126188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.35365551631441494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4883862272269963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29904338200275327, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3128218096051614, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.240398855209123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1281646205858794, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.413057544967421, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5234568716683299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.815108825802038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2963786110233566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.411498012229935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3583542343029298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0986278734769994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.35365551631441494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8179196419137025, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.0993594485752425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.00430867380595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38371685147960544, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8217404786878246, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6086455853704166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5497580663056394, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5234568716683299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6502732056110332, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9753446323181683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3692763603457065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.160291425829671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7052878221925816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2390085679774065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49571286444608825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.189411321165953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.997196533710002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.847303104586699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9729237107565272, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7459106877360714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0775611900843565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6086455853704166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4736710824534787, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6165261735328094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8318432432604395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07926052527755023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8301899454803314, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.177946043473683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2471789265930777, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0986278734769994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6257231715838216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6515212041866211, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9054798787539302, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.00430867380595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.717866036046705, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1168794670601994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5283007696318451, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.01023238101038, enabled: true}
species:
  - id: 158
    best_fitness: 5.375054784696004
    last_improved: 99
    created: 80
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018]
    representative:
      id: 9911
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5599470472298052, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.767385536275521, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8659688260573124, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.47473601978201074, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6219970925756811, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.6242637922686076, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4065850019907612, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0876163105141978, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.18479707881880036, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5997269127786952, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8700897119474746, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.49273496855060295, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.1530156421416806, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 5.954133355539659, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.0784525653578956, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.056118584788766, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0961474695498163, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.5487870853049337, enabled: true}
  - id: 171
    best_fitness: 10
    last_improved: 86
    created: 85
    members: [10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10038]
    representative:
      id: 9938
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.5234784479682255, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.16327080734986643, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 6.560381376634064, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0149282109010425, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.062045195258494584, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0768702055738721, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4771936954032704, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3706689432588176, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.38716454896358843, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.620710830550872, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.186703065523758, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.4423258980126454, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8145998226247549, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.259330398411148, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5876219991090523, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.41031164910453893, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.833438376952529, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6398970588883675, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.9408464771165288, enabled: true}
  - id: 189
    best_fitness: 10
    last_improved: 95
    created: 95
    members: [10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083]
    representative:
      id: 9968
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.187951650307166, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.7768201428786825, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.3026592618085386, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5240150999049258, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.8889373211409226, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.1348412534935823, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7250793252523449, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7742571584319217, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.37725285340146153, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8079194521129809, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.13115124822257873, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.09979990166188499, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0017737400919813, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.9474287223297413, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 194
    best_fitness: 4.992155354079573
    last_improved: 98
    created: 96
    members: [10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9995
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.2120340205846296, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.8318432432604395, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.07926052527755023, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3096452119228351, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.177946043473683, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.729393431273589, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2390085679774065, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.22004724042010348, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8820963853283812, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5136676457554178, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7399228812888652, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.533047664473972, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.5283007696318451, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.01023238101038, enabled: true}
  - id: 199
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10036]
    representative:
      id: 9918
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.8711221603879895, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.16327080734986643, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 5.8943683631274695, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0149282109010425, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.23712680667688057, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0768702055738721, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4771936954032704, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.05564973028954956, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2226049125732126, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2696245261562463, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.8512370616944287, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.3405391400054247, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7637671767281787, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4552522550069864, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.596308381553129, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5876219991090523, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7381879926719324, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8071314970673742, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.7216389451131735, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9851603814403469, enabled: true}
  - id: 201
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10037]
    representative:
      id: 10037
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.415608125397289, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.295012245685053, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 6.141295772225655, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.8985358732291733, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2832001164169244, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4771936954032704, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.1223518278604003, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8877788603364138, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.419085225672799, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2703271343752386, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.08197165556098002, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.925674107204326, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.3817249338598889, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.003004029791855, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.1729088362105333, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5870742670586597, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.481123665250909, enabled: true}
  - id: 202
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10058]
    representative:
      id: 10058
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.1801359569233023, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.3000591881244246, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.019633557583143668, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.019482209519037, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.40806981287433125, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.29953191020322, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.13900332996947, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8162636248070719, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.09172421215201798, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.2295552056164425, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.018443623998299685, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2089695386406213, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.1647848521157838, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.6462976604600519, enabled: true}
champion:
  fitness: 10
  generation: 18
  genome:
    id: 1864
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8420608560656806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20456612798037657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.619982329861857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2719194141425551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5865856903634412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6955461413751809, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.008313257689002054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4490196759152021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.548766496808675, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6905890053966917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6892736871466474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5166899045249547, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5611321363639603, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4404458210493472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3863479987084735, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2546942451587453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1281301933173142, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0205364356310898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1470398703474012, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.029446873047178142, enabled: true}
history:
  - [0, 0.5177009413771599, 0.010842294693602296, 0.06592557466812977, 0, 91, 3, 6, 20, 0]
  - [1, 0.6263127718636136, 0.015538485153836316, 0.08967171887094516, 0, 109, 2, 6, 20, 0]
  - [2, 8.483033559696187, 0.18023862970390817, 0.9490841112084077, 0, 294, 2, 6, 20, 0]
  - [3, 8.483033559696187, 0.26837993643992536, 1.1078683092585764, 0, 300, 1, 6, 20, 0]
  - [4, 8.483033559696187, 0.1732250917878118, 0.9050430394689344, 0, 400, 1, 6, 20, 0]
  - [5, 8.483033559696187, 0.13259827530282275, 0.8628340411653231, 0, 500, 2, 6, 20, 0]
  - [6, 8.483033559696187, 0.2018027536271553, 0.948514501928602, 0, 600, 3, 6, 20, 0]
  - [7, 8.483033559696187, 0.23177463851983596, 1.0517706575384322, 0, 700, 2, 6, 20, 0]
  - [8, 8.483033559696187, 0.35078484227409795, 1.2641518010014718, 0, 800, 4, 6, 20, 0]
  - [9, 8.483033559696187, 0.26462924697930706, 1.1210185755483966, 0, 900, 6, 6, 20, 0]
  - [10, 8.483033559696187, 0.30281925693915973, 1.0850257469098281, 0, 1000, 2, 6, 20, 0]
  - [11, 8.483033559696187, 0.4125885025556299, 1.2619114571686252, 0, 1100, 5, 6, 20, 0]
  - [12, 8.483033559696187, 0.5337628203165103, 1.3506926109278723, 0, 1200, 5, 6, 20, 0]
  - [13, 8.483033559696187, 0.5025154346957393, 1.5538910915112987, 0, 1300, 4, 6, 20.01, 0.01]
  - [14, 8.483033559696187, 0.642985615209249, 1.7657421292608655, 0, 1400, 5, 6, 20.01, 0.01]
  - [15, 8.483033559696187, 0.48824365686298576, 1.441224321067854, 0, 1500, 3, 6, 20, 0]
  - [16, 9.522146947308329, 0.6720572286465858, 1.6755540979078514, 0, 1687, 4, 6, 20, 0]
  - [17, 9.522146947308329, 0.8166216601397016, 1.9197458748251899, 0, 1727, 6, 6, 20, 0]
  - [18, 10, 0.7848139313105567, 2.1194812530132583, 0, 1864, 7, 6, 20, 0]
  - [19, 10, 0.9997638426595081, 2.253563400343665, 0, 1931, 6, 6, 20, 0]
  - [20, 10, 1.0011697132785136, 1.813117116689762, 0, 2031, 7, 6, 20, 0]
  - [21, 10, 1.4663850163033378, 2.330892478222803, 0, 2114, 4, 6, 20, 0]
  - [22, 10, 0.9525274398391079, 2.1611546890921565, 0, 2218, 5, 6, 20, 0]
  - [23, 10, 0.852539667602936, 2.023905029677132, 0, 2331, 6, 6, 20, 0]
  - [24, 10, 1.0521483542358214, 2.006262825339205, 0, 2422, 7, 6, 20, 0]
  - [25, 10, 0.8505824200733643, 1.8843839349661788, 0, 2517, 5, 6, 20.01, 0.01]
  - [26, 10, 0.6811055944213207, 1.8797854715943063, 0, 2626, 7, 6, 20, 0]
  - [27, 10, 0.8354695445429146, 2.2213429767740385, 0, 2718, 8, 6, 20, 0]
  - [28, 10, 1.2000911833536096, 2.3131911639349334, 0, 2819, 4, 6, 20, 0]
  - [29, 10, 0.8876160780510305, 2.0942336004539697, 0, 2931, 6, 6, 20, 0]
  - [30, 10, 1.173291085686212, 2.3036594006639706, 0, 3014, 7, 6, 20, 0]
  - [31, 10, 1.297087134425006, 2.4408753745318235, 0, 3139, 4, 6, 20, 0]
  - [32, 10, 1.637163671760101, 2.628767010632192, 0, 3237, 5, 6, 20, 0]
  - [33, 10, 1.9229505302044343, 3.0451369879005763, 0, 3300, 7, 6, 20.01, 0.01]
  - [34, 10, 1.706486111391053, 2.916079015651512, 0, 3400, 6, 6, 20, 0]
  - [35, 10, 1.4175565556391438, 2.7594516993470957, 0, 3500, 8, 6, 20, 0]
  - [36, 10, 1.7642431979198694, 3.0555955868571703, 0, 3600, 9, 6, 20.01, 0.01]
  - [37, 10, 1.6147886368574114, 2.9172939489363867, 0, 3700, 9, 6, 20, 0]
  - [38, 10, 1.8305075705067773, 3.0178699430463767, 0, 3800, 9, 6, 20.01, 0.01]
  - [39, 10, 1.6721231565811947, 2.9232349588759474, 0, 3900, 10, 6, 20.32, 0.32]
  - [40, 10, 2.1538516178486145, 3.4410823834746562, 0, 4000, 8, 6, 20.08, 0.1]
  - [41, 10, 1.8028040275456854, 3.0438857133501784, 0, 4100, 7, 6, 20.09, 0.09]
  - [42, 10, 1.931244782191502, 3.32939166712685, 0, 4200, 9, 6, 20.01, 0.04]
  - [43, 10, 2.5745435381448463, 3.7700983191107995, 0, 4300, 9, 6, 20.01, 0.03]
  - [44, 10, 1.5722038150981106, 3.0085891970728755, 0, 4427, 8, 6, 20.1, 0.1]
  - [45, 10, 1.7614579478908836, 3.2716640624166407, 0, 4516, 9, 6, 20, 0]
  - [46, 10, 1.9886460976620475, 3.071054488835078, 0, 4619, 9, 6, 20, 0]
  - [47, 10, 1.84011046047127, 3.3031798662008356, 0, 4717, 11, 6, 20, 0]
  - [48, 10, 1.9726125904905252, 3.393198333493951, 0, 4814, 7, 6, 20, 0]
  - [49, 10, 2.106932304153677, 3.658699547723746, 0, 4921, 8, 6, 20, 0]
  - [50, 10, 1.6762039474682167, 3.3402590298678434, 0, 5000, 10, 6, 20, 0]
  - [51, 10, 2.2548209619028867, 3.706351841142833, 0, 5100, 6, 6, 20, 0]
  - [52, 10, 1.6781137902810805, 3.275339143096255, 0, 5200, 7, 6, 20, 0]
  - [53, 10, 1.4668478929828692, 2.9032398233904053, 0, 5300, 6, 6, 20, 0]
  - [54, 10, 1.2229384040473865, 2.801232824370555, 0, 5400, 4, 6, 20, 0]
  - [55, 10, 1.1795371864455757, 2.6576227042375025, 0, 5500, 3, 6, 20, 0]
  - [56, 10, 1.593700466719302, 2.9865344663483544, 0, 5600, 10, 6, 20, 0]
  - [57, 10, 1.7225746907006398, 3.0042950919746043, 0, 5700, 6, 6, 20, 0]
  - [58, 10, 1.373908337829432, 2.963652024025349, 0, 5800, 6, 6, 20.01, 0.01]
  - [59, 10, 0.900262299447464, 2.3242839012103964, 0, 5900, 7, 6, 20, 0]
  - [60, 10, 0.7092877989731567, 2.107207888857913, 0, 6000, 11, 6, 20, 0]
  - [61, 10, 0.9371514967766517, 2.249457037250243, 0, 6100, 8, 6, 20, 0]
  - [62, 10, 1.6744430354953992, 2.669483111149252, 0, 6200, 6, 6, 20, 0]
  - [63, 10, 1.3855560687324444, 2.5249789765152366, 0, 6300, 10, 6, 20, 0]
  - [64, 10, 1.2472959082419157, 2.4467382547802274, 0, 6400, 6, 6, 20, 0]
  - [65, 10, 1.3174997125507237, 2.3932273682879455, 0, 6500, 9, 6, 20, 0]
  - [66, 10, 1.4784077482112326, 2.4149780964726597, 0, 6608, 8, 6, 20, 0]
  - [67, 10, 1.230029256802372, 2.2300051785509765, 0, 6719, 5, 6, 20, 0]
  - [68, 10, 1.173199832681141, 2.3658770231278328, 0, 6800, 7, 6, 20, 0]
  - [69, 10, 1.0984257427253663, 2.2444188039358464, 0, 6900, 7, 6, 20, 0]
  - [70, 10, 1.2605944948184271, 2.5228275967928537, 0, 7000, 10, 6, 20, 0]
  - [71, 10, 1.6747588855123197, 2.849806983462593, 0, 7100, 9, 6, 20, 0]
  - [72, 10, 1.5667736809923307, 2.74895589017604, 0, 7200, 8, 6, 20, 0]
  - [73, 10, 1.768977996812209, 2.902359460994186, 0, 7300, 8, 6, 20.01, 0.01]
  - [74, 10, 1.824280392869818, 2.8941096665974952, 0, 7400, 6, 6, 20, 0]
  - [75, 10, 1.7360738038350154, 2.685009441003988, 0, 7500, 8, 6, 20, 0]
  - [76, 10, 2.005180871824193, 2.9953789130484836, 0, 7600, 8, 6, 20, 0]
  - [77, 10, 1.7547549864083447, 2.772170490122702, 0, 7700, 8, 6, 20, 0]
  - [78, 10, 1.4157539336518083, 2.558453917486913, 0, 7813, 10, 6, 20, 0]
  - [79, 10, 2.1100176234800414, 3.0205921709477184, 0, 7933, 10, 6, 20, 0]
  - [80, 10, 2.5233355592659836, 3.2752951794159775, 0, 8000, 11, 6, 20, 0]
  - [81, 10, 2.5834210990831297, 3.2424973430767583, 0, 8100, 7, 6, 20, 0]
  - [82, 10, 2.6655130644669858, 3.412188334583012, 0, 8208, 9, 6, 20, 0]
  - [83, 10, 2.323127316641119, 3.1103917651793602, 0, 8306, 10, 6, 20, 0]
  - [84, 10, 2.0977453104592594, 3.385300584450227, 0, 8400, 10, 6, 20, 0]
  - [85, 10, 2.17936123283104, 3.3759742785938878, 0, 8500, 6, 6, 20, 0]
  - [86, 10, 2.6366352174157526, 3.4283563957524366, 0, 8600, 6, 6, 20.01, 0.01]
  - [87, 10, 1.564080516937299, 2.8453981267910575, 0, 8700, 6, 6, 20, 0]
  - [88, 10, 1.3018535580143171, 2.9257018773336605, 0, 8800, 7, 6, 20, 0]
  - [89, 10, 1.4466127506565147, 2.8050859605512093, 0, 8900, 7, 6, 20, 0]
  - [90, 10, 2.1585254359538184, 3.4250024205323046, 0, 9000, 8, 6, 20, 0]
  - [91, 10, 1.8442347894793647, 3.0874044823894424, 0, 9123, 9, 6, 20, 0]
  - [92, 10, 2.4385660246136425, 3.478960220812796, 0, 9210, 7, 6, 20, 0]
  - [93, 10, 2.6356123172449544, 3.616009272461931, 0, 9316, 7, 6, 20, 0]
  - [94, 10, 1.974051269123441, 3.230535864159305, 0, 9416, 9, 6, 20, 0]
  - [95, 10, 2.0577546502790316, 2.9552617072246745, 0, 9522, 10, 6, 20.01, 0.01]
  - [96, 10, 1.833721155009428, 3.008060601829848, 0, 9663, 9, 6, 20, 0]
  - [97, 10, 2.5949573729255344, 3.391349566409049, 0, 9732, 11, 6, 20, 0]
  - [98, 10, 1.9597241537538341, 2.9195163096248145, 0, 9825, 6, 6, 20, 0]
  - [99, 10, 1.9832633019412163, 3.0145145139015446, 0, 9940, 6, 6, 20, 0]
# checksum fnv1a64 6d65f70107900ccb
