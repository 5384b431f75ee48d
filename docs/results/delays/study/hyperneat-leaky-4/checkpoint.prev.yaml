taugait_checkpoint: 1
generation: 99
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

rng: 6060548495217470055 12216386771413773352 8996522961596252757 9590208269824727654 7311886705396109751 6916113974391267059 11139885301583830111 15244543371764737409 70203700769905970 9312717886779957461 9726433185791974127 6691088675455219162 5680127158388515914 6359992386962766300 9760078429499528475 695679355583872908 18201926385049973782 14024248886098643062 14164928871765765638 2534809722943051221 11089665416115171614 1537615782454743719 14058954225686327081 12488660066464918021 3782623859176112233 6202686158070285646 5431751255887048513 13479534107717006784 14003694353212701096 3681877355047878222 2322684219559200017 7481188081663526684 12247758839148014237 17466332297526707009 3057287187629402566 17866107167231308369 5277726254378235403 4549162744029160027 9299048330586331332 3330257695796961349 5667405010428250560 5200958843785613120 3432988547860731725 11253272291687452440 13203103575120509179 3060895874746140470 2331232714640884864 2722404698273478877 13651906011400081665 10974776098181633083 12542576358442227208 3066673036827747573 13230903381319403148 16953704197930630640 14408748046826453109 18007837328056001607 4646360533759670103 17103047982723847204 6719519903214092382 12229603236182015687 8105545884893030893 2372341255156667406 13734728226518741206 12760089908233770201 17733411692515701414 12682579723531380267 11908789737477580526 15117807805079493436 3481366887805471591 10502302041847698222 13735874878036850056 16745225619361528141 9224421702440813687 4318752845049819773 11884745958681805928 2291662172467558833 9751100208387775085 1904044306875843074 8532893977392371777 16604238663240455169 16118308839354680985 17608126119983504020 7510775521940073405 7442054923514930396 16689418548191831905 6530112655890588980 13955275412595891699 9344018704239582201 10931522521485531166 17383158632093056534 8827718699861221868 16666649899274132805 8070014965090461704 4088467473708273166 16375516061149075075 5442198478663428846 17531297354041940298 3721699026592521840 13715023552646746541 17924194238484968865 17661638578876414761 10226442137036603380 14799760840259636649 5546729507131882435 444876397266922017 5741709374900154433 16181117879385100340 785947942801189024 14474306511653196878 8496562790071797588 14045947995288200672 14819750176935226740 14205275437987603662 2725156358151299481 17205421346244858900 17723574662312581126 5847630997002084644 8312775718172396491 15907399883464948043 10888348993006624635 8734444992097625715 13706719758956804972 10511828963417168839 4050805937069527117 1588028907101532984 2864692586040819235 9214194815369704690 2684077770231278630 14796397284164950440 8634345274326541097 747852290580541848 9002537512360548191 12681101558102583247 8528144968013149034 2972886015931695928 14744052666965420900 44992248668657279 2520042654616207704 4434118701123423556 937863348685886963 9352081080839570680 4309639041131792408 18004666650494543017 6444257665864004188 5940017891950802129 18105731052565952152 9732454915986431181 9702266432812220377 2446341801796821010 8285117939512151859 17120684179124081852 2333848327059123481 13345299242157305141 8150888564184431091 11536721992175476384 12749638713635141741 4501160410268303034 9744409817883966978 17862711790518069887 10650120816198930016 14036381079963785392 3467651141802118295 509967944689549951 13277764861264523562 7694519057390123998 1594629828845379384 9936773965246842104 5900412178402244111 17391736300326264606 18315236462509859529 17334567718719173819 14044880567197257793 11453122180625362132 14540867889998042821 11698928430081051789 2082712831068370633 6525594996286597613 11794493143720655691 18216792202291959283 583343608252252744 3293168511186779546 14446836088299783800 4874050484403732260 4543642859089124938 4867536405324102811 10136062737358071674 2684192488905960310 392661124902444438 11154730004666625443 8272471039229763071 7100767281656534155 1283730336865292307 11066082945966134154 3667249391371505188 1215443374346508712 14830072035413742450 12408529047271495250 2747322648780934504 9635858966811479224 15357009808601764177 5992262801060695203 5677656733851641256 12181691665323503394 14387467819592655236 6463062622266852808 10286223118588160529 16944258633576815214 15648074381625117496 14333301721418953735 10118543932036949642 887248474593681746 2973138835240770509 9201494694269275338 5350557805681228 3515261561756371103 1623703526886126827 12331938618539206718 9721359794558364258 10063531541921299079 14198353599086544385 6160086021708155088 16256859377247164982 2534469346307285927 8042561167325849577 13833342458142492630 9442764479246684172 11443362669269285042 17688339784438665907 3239607538538891201 901213385158874404 18148617042013324284 14714289465459494823 1642405611653376698 2743904514687184840 1749205003706414821 8927167021735600705 5183988521680176856 11834785952774377057 10857587577099701225 13440758682514178331 12975720757241342673 15496744631687938249 1744370853726074648 6591678160872824197 3002099261470237701 12934878826408193424 10444795916357032351 2376187295039442804 13606563973610010848 16867652365812708190 2607680458553097850 3276284586857887431 10442179351859312017 860217664613869692 15073099344380125520 3939613506800582065 85773594390481681 5553249428062032938 7286782504728725573 1217050264643653717 5502178900690957264 5345600229523263217 858091967963996178 14864879507771957482 1772849180224051997 14533698542164693220 10911780938092521823 12293320842870217092 12484232862657246324 18331028806186127043 10596265752041367841 17472655858837653910 11411007159281217139 4174986866948881689 11147429838641482165 16756579209339936166 1788122964248533496 11522383808757364691 10984923533661062854 736470996591892195 16231040635375033566 1902192772968651006 8022744304901875381 11138317415370388103 17935477347652473846 16297378176343245450 15917974854266798199 17752320996960504918 14589662481561576184 16396586308573721066 12137281695793341801 10476224950501478190 14449572496542998935 9396982643785484714 1244142285353051925 15747599387638214411 4213460744755939684 5614636633473513877 5570138378763070194 5306778283437902035 9949051578517949563 14276135645748028315 13180658835196244728 10190005043535012095 15984788181032895377 5905349929853462866 14947852881290321431 14463889063434030345 3925683649713592950 6561362815866662625 15780771456515723 1080631796059075767 232
next_genome_id: 10000
next_species_id: 22
threshold: 6
innovations:
  next_node: 14
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 10, 16], [1, 12, 20], [2, 5, 2], [2, 6, 7], [2, 7, 10], [3, 5, 3], [3, 6, 8], [3, 13, 22], [4, 5, 4], [4, 6, 9], [4, 11, 18], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [11, 5, 19], [12, 6, 21], [13, 6, 23]]
  splits: [[0, 5, 9], [0, 6, 8], [1, 5, 10], [1, 6, 12], [2, 6, 7], [3, 6, 13], [4, 5, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9699742601637741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9410505408571952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2883267211587697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6651227249496117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7793777003717792, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2752424201362822, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.39101658150001, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6433214720315094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4490476537045537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4893085968654799, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9176648153319952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5289836505206227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7690012863506619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.814605095621949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.758766698912897, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.883617104883115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7272241041015257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03160681069248383, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7270656940611107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239806936096183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.328805154637304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.169115966100547, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8373971044996332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5344301039055586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3865772242420053, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1144537356893274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2939242929043362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.798766116775079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.261515223507744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9221295167316467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1313296101323418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6885001124875914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0526888282030733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.71207503463393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.1832757911489935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4393458681500317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5344301039055586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5977233641270989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6651227249496117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7350853459350397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.600032258922795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9492853396894938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2783373023216642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9602625867342642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9699742601637741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7353307777251312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4648694574286751, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.017464669015981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3206813423339221, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9410505408571952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6890100063460969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2831706925735733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4305527578845243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.969623329847477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.369781013122506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6372803867504997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0443398423958459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.806015627440587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4648694574286751, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.814605095621949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2711949776309375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1164954883132652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.014877781003067414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.596938585582027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6069077723276814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.411400001898646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3071294885803828, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5519231893984329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.43013860164463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16445021757743247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6706383795149102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.014106200745111819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7418397713092375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.569042629233104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19537297676596532, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3041645045845405, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5977233641270989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15780809660715034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7350853459350397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3548981172297145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.883617104883115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1516853930110524, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.014740225137288065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4176376798996906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9221295167316467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8231665910463883, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1516853930110524, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.241842758026944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5977233641270989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5289836505206227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47705831412691335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.814605095621949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7460763190497393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.883617104883115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9734555665981275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.014877781003067414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4939256615728174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6069077723276814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32761751786703985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3071294885803828, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0283763590570616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2671018573391413, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2612798489986132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.044297976131904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2248823658000667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3585456384433285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9399851027613713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3351351550098385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.485933805919098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.743912862041791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2612798489986132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.297564833858799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4545303591948855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3585456384433285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0435189462588548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.230708131436408, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.611340150177018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.014740225137288065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6385873578588015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.445529551614127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.659883924698593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8231665910463883, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.951286230088294, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9619899942791421, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2176728033378628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.651468214564185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2887430481892705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.2744414458414965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2248823658000667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.421738871083761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9399851027613713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9540077338724766, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8266622868276279, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8080649469218439, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.585253346184228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.795184172708729, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9410505408571952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2634173633208512, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239806936096183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.816872037720276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.261515223507744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9221295167316467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.585321999131453, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.34551998016614327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7350853459350397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.814605095621949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.883617104883115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3863788975525413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8894791333984142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8363894728029322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.328805154637304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16445021757743247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1550318235472523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9734555665981275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0420875663247435, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4041752348778327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.485933805919098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.439739897138224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.94648159907522, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5088987915289325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.572774932399648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3643052667094842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9734555665981275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6672906668315006, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.028964719652584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.969623329847477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.369781013122506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8181874089320722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4897810293161151, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0283763590570616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2248823658000667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6733165913053645, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9399851027613713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1001231736141075, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5191341358125143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7742593408913836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.468794748703585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3543905448245491, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7032251499779505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7005782577181794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16239861777040154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5977233641270989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6984583923805978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7350853459350397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6611332407018047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.024257958292724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4393458681500317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9734555665981275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9619899942791421, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2176728033378628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.31185391433058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7104252212429443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2887430481892705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.52473872188663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.465800807818689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2232120525204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9734555665981275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0420875663247435, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.028964719652584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8157250982087485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.282918213977045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.54069981897497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29863309993057263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4412904566787978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4134332198762579, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2633907757200316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.445529551614127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5590890082813433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4041752348778327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.439739897138224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.969623329847477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.7660524157890665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8181874089320722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2676694822038668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.38241839705152003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.278968415163591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8157250982087485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.249335734589229, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3546970118400264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6517051982592664, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.38241839705152003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.278968415163591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21382576488702365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2887430481892705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.359873263992714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.249335734589229, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.421738871083761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9399851027613713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6517051982592664, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.611340150177018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5285979682790516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6385873578588015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36440053101926045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8894791333984142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.014877781003067414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.596938585582027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16445021757743247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4897810293161151, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.033394485659246076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8098367145030374, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.651468214564185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2887430481892705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6338170640613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2711949776309375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9399851027613713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5340156000525826, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.379409993050159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8363894728029322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1333520557037535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.885313226388112, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.007706837270682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.465800807818689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6688577885809038, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9734555665981275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0420875663247435, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4041752348778327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.485933805919098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.439739897138224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.94648159907522, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14855648080535122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.230708131436408, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6179720364214776, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4648694574286751, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.235344187922125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.710285454516653, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4997235166243517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6890100063460969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.338208009857915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7077268437736277, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8002193725709627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40985943245069123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46172036185253673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.550659742245331, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3546970118400264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6517051982592664, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9699742601637741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.990382723492927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8821753168396961, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5735078220732543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16239861777040154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6470110476857732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3009248587019173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.527774291320441, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2606091770848729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5344301039055586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2261215136163834, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.38241839705152003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.278968415163591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9019562523298319, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3268247880783464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1581831249454304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1516853930110524, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4319952159918903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.556969976557848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3930165548287493, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9221295167316467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1516853930110524, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1788903482823543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.40546587796678, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6902654445764085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.94648159907522, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.634427895918589, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.572774932399648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9399851027613713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.230708131436408, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6122414877647345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1152088859944667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.9986009951101007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2606091770848729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2261215136163834, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0874843091283397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7459001054462564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.38564210169648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.188008215152485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0950604127764831, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09922962831033999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2261215136163834, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4488473685864767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.028964719652584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.791496453000895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7356040095649455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.969623329847477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.369781013122506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16445021757743247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5309131624919001, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.606086080688756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3097212953278676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22203887622702734, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1333520557037535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.687266440387065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.465800807818689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16239861777040154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0420875663247435, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8894791333984142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1709645707703824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47306347449381986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.328805154637304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35959351057074207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4897810293161151, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4490476537045537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.367470846344354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0750971075310272, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.596938585582027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.2435663181686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2574899285750942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16239861777040154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5721254078273816, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4556507885692738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2831706925735733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3007465321999638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.969623329847477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5766245696511554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8181874089320722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1144537356893274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3009248587019173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4648694574286751, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26105492577267264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05237167999649789, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6890100063460969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3239885247149954, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10351344561586284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5977233641270989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5968896626011433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5090713177318307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.885313226388112, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.007706837270682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.465800807818689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.636575665656097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9734555665981275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1144537356893274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.414477482408187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3007465321999638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.235344187922125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.369781013122506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3803615604395533, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.485933805919098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4648694574286751, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.94648159907522, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8608830429538425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5060548009675271, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8612505540321005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9386725422018267, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.448746807516796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.429163948769989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8595001364309025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3007465321999638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.969623329847477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.369781013122506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8181874089320722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.218679362375307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239806936096183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8079425163045992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.261515223507744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9221295167316467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1516853930110524, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.966992601405005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.014740225137288065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3740030993481258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8879440739586284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6385873578588015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.369781013122506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8231665910463883, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.951286230088294, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.014877781003067414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7365565139219754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.087551940365138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6069077723276814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0211802467738536, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4041752348778327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.485933805919098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8597861676390064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.034291426749475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.710285454516653, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.572774932399648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6843979894997214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6517051982592664, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6470110476857732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9997512074771602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2515565754371503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.540580920874144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6138863055159528, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43824974555633617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.260784887817474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.902272898078613, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3317329830857543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6879601720367412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6651227249496117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2612798489986132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2248823658000667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.382620730907644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36717926650192423, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5977233641270989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5289836505206227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7350853459350397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.500132172915129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.3196396992252195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.025980116505315953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2711949776309375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9734555665981275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2408420688893702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.806015627440587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4107627173447763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3024933931466917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2626661157980066, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2823684287675763, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7456108272885892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.806015627440587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4648694574286751, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17914362458890792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2711949776309375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9386725422018267, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6470110476857732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3009248587019173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.394675575820154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45873239108248653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6126366668020036, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3651590991858285, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08210914240202905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.300224691808338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6651227249496117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3543905448245491, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.39101658150001, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21245358935932632, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5788058018261326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4490476537045537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6902614936612379, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3064708230585613, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2176728033378628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.651468214564185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2887430481892705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2248823658000667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.421738871083761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9399851027613713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7025762959397255, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.611340150177018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8210101360499502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2833028981766992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.747653740153301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.445529551614127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46172036185253673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4393458681500317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4924700682293164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2313404020190728, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.367470846344354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.258642386231653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8002193725709627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0251744574829607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.710285454516653, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7166745113899752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5576045606640886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6517051982592664, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.495183773813313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5977233641270989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3722726025704817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7350853459350397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.37791010857182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.025980116505315953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5093591584650925, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34653179063688166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4929768611050944, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.762340821808908, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.301962142379936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3543905448245491, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.328805154637304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.025980116505315953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4897810293161151, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5344301039055586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3009248587019173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1501316155207668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6315295883398735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.54069981897497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3546970118400264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2261215136163834, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2214788586591245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5289836505206227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7350853459350397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.814605095621949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.883617104883115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9734555665981275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3671385545384004, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.029743215407433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8356513045790154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.034291426749475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.875414689021786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2248823658000667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8987464272144289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.040983760769405, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6491666802472276, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6923013399293385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0774390612700247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6651227249496117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8002193725709627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2612798489986132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.912323243132955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.249335734589229, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5576045606640886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.975567893086609, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.197268847384236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2831706925735733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3007465321999638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2719849735674078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.369781013122506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4586998157263948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5314279103999633, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0879989297004613, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8894791333984142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6782354454272845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.288970940839668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.328805154637304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16445021757743247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5344301039055586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0739084978918254, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.367470846344354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1333520557037535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.674864126264117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7468444556396203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16239861777040154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.367470846344354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1333520557037535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.885313226388112, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.445529551614127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7057071725153792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5455903816046859, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.764558896687647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2176728033378628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.651468214564185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1991016039353073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.045818124159577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0738338230328384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4862372598070757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9734555665981275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7360729139905561, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6470110476857732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6835439680361706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6521019392532903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5308699550563286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.230708131436408, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6963717836493384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.806015627440587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.104876229877691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.025980116505315953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3696199462255392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9386725422018267, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.367470846344354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1333520557037535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.885313226388112, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.81743362657137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16239861777040154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8363894728029322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.323428740511981, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.192092232620531, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6069077723276814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2626661157980066, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0420875663247435, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.21439634327416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2883267211587697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1356633973454286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3543905448245491, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.39101658150001, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.025980116505315953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.03498859998364, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0140941662120115, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4523877734463988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3007465321999638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.969623329847477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.369781013122506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8181874089320722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.54069981897497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5533103839891026, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3572967065965216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.028964719652584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3555965984581944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.328805154637304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16445021757743247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4897810293161151, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5344301039055586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8183051901056655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8157250982087485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.235344187922125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.396451367595935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3539619603489936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6890100063460969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.367470846344354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2393945481443427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1333520557037535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3362367155083654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6069077723276814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16239861777040154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3071294885803828, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.048486574382914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.729639600696502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6651227249496117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4648694574286751, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2612798489986132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6656302690957743, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1841615386360969, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2711949776309375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9386725422018267, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38513671657059, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2831706925735733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4523877734463988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3007465321999638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6315295883398735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8475907971542496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7580323104600133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239806936096183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2316675734159557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.885313226388112, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16239861777040154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8275937577110581, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.812736687396826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.278968415163591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8002193725709627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2612798489986132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.973696950871308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8379681464515427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9399851027613713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6517051982592664, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.838587362131522, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.028964719652584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6651227249496117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09866341296537362, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0089521311413579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4897810293161151, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4490476537045537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.611340150177018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19261155440845065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6385873578588015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.445529551614127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4063073307092462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5908763452469579, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7262424475010925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.951286230088294, enabled: true}
species:
  - id: 18
    best_fitness: 10
    last_improved: 67
    created: 66
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9825
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.205907608759414, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.38223315664627466, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.053598133610834375, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.852470710673951, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -4.451123308820343, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.763813267045882, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7860099669229801, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5177015376103964, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6833627766162869, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.472244963879998, enabled: true}
champion:
  fitness: 10
  generation: 29
  genome:
    id: 2957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9221762924418319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6703455032741372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3597636203746208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
history:
  - [0, 1.3598462469663368, 0.024982898226582485, 0.1755706327705922, 0, 85, 1, 6, 10, 0]
  - [1, 2.8468067175749656, 0.04240613044431091, 0.3126410292784676, 0, 145, 1, 6, 10, 0]
  - [2, 2.8468067175749656, 0.03901930158695464, 0.28936645200230504, 0, 200, 1, 6, 10, 0]
  - [3, 2.8468067175749656, 0.04107781588389772, 0.295868127026397, 0, 300, 1, 6, 10, 0]
  - [4, 2.8468067175749656, 0.03933006421731058, 0.2897099088372028, 0, 400, 1, 6, 10, 0]
  - [5, 2.8468067175749656, 0.040987940238242856, 0.2961285582533468, 0, 500, 2, 6, 10, 0]
  - [6, 2.8468067175749656, 0.05134102998004509, 0.3049666674517791, 0, 600, 1, 6, 10, 0]
  - [7, 9.999938964013511, 0.2173143535638753, 1.1746969885647525, 0, 794, 2, 6, 10, 0]
  - [8, 9.999938964013511, 0.1351940029294952, 1.0277702269925781, 0, 800, 1, 6, 10, 0]
  - [9, 9.999938964013511, 0.13739737444828948, 1.0364233016950355, 0, 900, 1, 6, 10, 0]
  - [10, 9.999938964013511, 0.14468061438003715, 1.0526882136860676, 0, 1000, 1, 6, 10, 0]
  - [11, 9.999938964013511, 0.2244139525818159, 1.1437045248611306, 0, 1100, 2, 6, 10, 0]
  - [12, 9.999938964013511, 0.20816386335839915, 1.1768556439172366, 0, 1200, 1, 6, 10, 0]
  - [13, 9.999938964013511, 0.18876416939064244, 1.0922002102515418, 0, 1300, 1, 6, 10, 0]
  - [14, 9.999938964013511, 0.22051932232072843, 1.1724519513944835, 0, 1400, 1, 6, 10, 0]
  - [15, 9.999938964013511, 0.2945881761584521, 1.2827358201428534, 0, 1500, 1, 6, 10, 0]
  - [16, 9.999938964013511, 0.4196765296124753, 1.5842238982489425, 0, 1600, 1, 6, 10.01, 0.01]
  - [17, 9.999938964013511, 0.21057643590356828, 1.1868940687924514, 0, 1700, 1, 6, 10, 0]
  - [18, 9.999938964013511, 0.12740239946791848, 1.003000477388362, 0, 1800, 1, 6, 10, 0]
  - [19, 9.999938964013511, 0.16480748321731184, 1.0584601860218563, 0, 1900, 1, 6, 10, 0]
  - [20, 9.999938964013511, 0.2096725616925569, 1.234866098058693, 0, 2000, 1, 6, 10, 0]
  - [21, 9.999938964013511, 0.18251852264578175, 1.0243896625399194, 0, 2100, 1, 6, 10, 0]
  - [22, 9.999938964013511, 0.2188767721142298, 1.1245774915980222, 0, 2200, 1, 6, 10, 0]
  - [23, 9.999938964013511, 0.3040448546841992, 1.213053505949258, 0, 2300, 1, 6, 10.01, 0.01]
  - [24, 9.999938964013511, 0.2758629564278993, 1.2625460824826726, 0, 2400, 2, 6, 10, 0]
  - [25, 9.999938964013511, 0.35871839976675846, 1.589303989564794, 0, 2500, 1, 6, 10.01, 0.01]
  - [26, 9.999938964013511, 0.33501837238868937, 1.379940045704262, 0, 2600, 1, 6, 10, 0]
  - [27, 9.999938964013511, 0.40973805440523514, 1.5575370908962274, 0, 2700, 1, 6, 10, 0]
  - [28, 9.999938964013511, 0.33963271821661833, 1.2968284137167663, 0, 2800, 2, 6, 10, 0]
  - [29, 10, 0.28117658091923414, 1.422943095154963, 0, 2957, 1, 6, 10, 0]
  - [30, 10, 0.5115817990670876, 1.5691858499515081, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 0.4386364368885504, 1.7241429333500946, 0, 3100, 2, 6, 10, 0]
  - [32, 10, 0.39790322955358776, 1.3183820051349815, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 0.6920644375747298, 1.7315285548545485, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 0.6111616650653383, 1.8698941477182187, 0, 3400, 1, 6, 10, 0]
  - [35, 10, 0.4999212691187088, 1.4561875913953375, 0, 3500, 1, 6, 10, 0]
  - [36, 10, 0.7775712862071376, 1.8660498995373715, 0, 3600, 1, 6, 10, 0]
  - [37, 10, 0.7644281982055797, 1.9745415823105117, 0, 3700, 1, 6, 10, 0]
  - [38, 10, 0.4209085302664747, 1.3865270137305832, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 0.4205819880382636, 1.3047949636485532, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 0.3872471996741514, 1.2886906262973443, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 0.6439262938803257, 1.5520680311091277, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 0.8412623088151728, 2.16464573052321, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 0.6515215422754312, 1.7847763931045475, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 0.6741015844304736, 1.717113392207628, 0, 4400, 1, 6, 10, 0]
  - [45, 10, 1.1858538937095389, 2.3801000109184622, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 0.6195789151163748, 1.6302824878767053, 0, 4600, 1, 6, 10.02, 0.02]
  - [47, 10, 0.8283070001495031, 2.03819276603855, 0, 4700, 1, 6, 9.96, 0.01]
  - [48, 10, 0.9879994692522106, 2.122701071197295, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 0.7945423042067326, 1.868376586617659, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 0.5646197456798108, 1.553597193683771, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 0.7293892731404619, 1.8331849344157143, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 0.895813766511575, 2.1855315368564714, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 0.7548480604028863, 1.9865488540643534, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 0.8276927583617778, 2.0721855416569976, 0, 5400, 2, 6, 10, 0]
  - [55, 10, 0.6911129471881289, 2.001537317832303, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 0.9159648677922074, 2.0609589291738026, 0, 5600, 3, 6, 10, 0]
  - [57, 10, 0.7161203645285487, 1.8295920827654109, 0, 5700, 2, 6, 10, 0]
  - [58, 10, 0.7082539591264798, 1.9058759453370562, 0, 5800, 2, 6, 10, 0]
  - [59, 10, 0.8872612816863515, 2.162133120301925, 0, 5900, 2, 6, 10, 0]
  - [60, 10, 0.703359687670504, 1.5468144869044533, 0, 6000, 3, 6, 10, 0]
  - [61, 10, 0.553070931714258, 1.525497444005438, 0, 6100, 3, 6, 10, 0]
  - [62, 10, 0.5201823316784565, 1.5101467089167127, 0, 6200, 3, 6, 10, 0]
  - [63, 10, 0.6370109574271742, 1.6175922533465819, 0, 6300, 3, 6, 10, 0]
  - [64, 10, 0.8742256355299506, 1.9369242595312404, 0, 6400, 4, 6, 10, 0]
  - [65, 10, 0.8849363787945986, 1.79228204488746, 0, 6500, 2, 6, 10, 0]
  - [66, 10, 1.0560102943374545, 1.9356700574215868, 0, 6600, 2, 6, 10, 0]
  - [67, 10, 0.9029091144956815, 1.9005334529256306, 0, 6700, 3, 6, 10, 0]
  - [68, 10, 1.5141767137727271, 2.878468737345661, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 1.3405010432707218, 2.784247407399142, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 1.2221724415833628, 2.476898586357797, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 1.8926395397712157, 2.9162657397354943, 0, 7100, 1, 6, 10, 0]
  - [72, 10, 1.3537175295503445, 2.458063519312521, 0, 7200, 1, 6, 10, 0]
  - [73, 10, 0.8461930705026159, 1.92724710199615, 0, 7300, 1, 6, 10, 0]
  - [74, 10, 1.4687766706800767, 2.7011071157379467, 0, 7400, 1, 6, 10, 0]
  - [75, 10, 1.5161835448687828, 2.80452514069683, 0, 7500, 1, 6, 10, 0]
  - [76, 10, 0.9944168757996675, 2.374524769732448, 0, 7600, 1, 6, 10, 0]
  - [77, 10, 1.0629371445162554, 2.275579673188291, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 1.4230894192109504, 2.763690357495699, 0, 7800, 1, 6, 10, 0]
  - [79, 10, 0.9982512397429147, 2.2261153638095923, 0, 7900, 2, 6, 10, 0]
  - [80, 10, 1.1404793622990579, 2.273832680189632, 0, 8000, 1, 6, 10, 0]
  - [81, 10, 1.1591637428466868, 2.153803737273206, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 0.9115479468900355, 2.245554501381592, 0, 8200, 1, 6, 10.01, 0.01]
  - [83, 10, 0.8157068971779401, 1.7653261849203803, 0, 8300, 1, 6, 10, 0]
  - [84, 10, 1.2604969266931922, 2.374029926266994, 0, 8400, 1, 6, 10, 0]
  - [85, 10, 1.3970321486198174, 2.569717940070755, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 1.3715286106146605, 2.746990748782484, 0, 8600, 1, 6, 10.02, 0.02]
  - [87, 10, 1.0116560788667959, 2.03395729755959, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 1.036295525579587, 2.260310536612638, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 1.4893743404387054, 2.537548745030778, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 1.471905758012018, 2.5180284073931074, 0, 9000, 1, 6, 10, 0]
  - [91, 10, 1.2229631325734898, 2.495899119016886, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 1.3838619162024526, 2.388933252554216, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 1.29258452680054, 2.5776646412239135, 0, 9300, 1, 6, 10, 0]
  - [94, 10, 1.2456489832698008, 2.4677484417708686, 0, 9400, 1, 6, 10, 0]
  - [95, 10, 0.8292731260781714, 1.836684991552276, 0, 9500, 1, 6, 10, 0]
  - [96, 10, 1.4622283367521454, 2.7557012890126322, 0, 9600, 1, 6, 10, 0]
  - [97, 10, 1.3947672783032738, 2.8040565943790416, 0, 9700, 1, 6, 10, 0]
  - [98, 10, 1.372800763705644, 2.6303334098051847, 0, 9800, 2, 6, 10, 0]
# checksum fnv1a64 48ab2edd36a2cbad
