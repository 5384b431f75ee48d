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

rng: 17485437056695680577 241727026975607589 4680313573910482954 11565864473044741258 12604214247321634987 15738478354488853701 11796262587567775474 8772344716269655 10323643798664387479 8296895987464695582 1036514954325890250 14917875910460565312 6495284841253289997 5414860325345254777 6043580773783799303 17764004446501147182 4595370148849163508 6204605004925075111 9506587827632327294 16730857428947485646 13836700044521550818 13877674438206018348 4159171816880810351 6034767235853495365 15014286721727804001 4190336541776613001 11003887137333239927 18388585961470342738 6247660105789317262 8393351267530572809 8414049894808643674 15713318544914521083 15909635900259151851 17285633953296243581 11252728355615534708 9032664631082265574 3858487629198031559 14929440875944633591 653941624502230009 8980885306876382954 9577017440533768132 2313477423016566924 4458062289669912712 5987889685792982682 2289878074688605051 6978994303216974447 12274625605772136455 16543634937646232519 8993213752378035966 11190639821344203888 17083358509523111554 1079933299455171632 16206552983216046809 18038899870894497709 16372500693842515433 1384202306879334970 260372010989280080 17706761025309105921 5096349403731344607 14347054216859530754 13060800465976558488 15451955841189314983 14198072403788283496 9893655919453470705 9041770209736742881 10434935953351981390 2038051245068072708 8618343489822448644 3495995081673805871 12862435931200125511 8345844906032606992 14937790045419561974 7692268469124717488 4304836149418044583 18357725864760949651 15453446935074424438 1860282703927221936 2325488778971897161 13103255877334064267 520558822311027218 13326672141142429903 14164386953250808808 7776370371778692738 17026567323859857027 11619612903188735583 6516033413034606333 9352807380363338599 14063192759224590562 2716698127014465834 385887372968798205 4911184393866534829 9985589095334334516 8094963664270499153 17856204025997852447 16236431039993506295 6704000515722713005 18395844698599180870 3826342279419996045 8232594699941840236 15280161144409230238 15011607917993546695 15168482926546002305 8568185022075099414 16653039352427493093 15634425487067790272 17686835065976949029 2003865763116055336 7646179090359582834 12529003632559149042 352423959021951899 2767308700008520814 12084912293246452065 4917517783217816336 12250349960514511146 16530897744626270942 13774256703939112174 11739577144997339901 9629385791664034442 7306195726812448787 5186374446683786235 13992612590504826712 5453202252352153347 9701366321883533705 4556733345015183123 4032117090445330695 8665773853612683513 2931503865865569948 16090898264162130635 12534463278879336847 1474481931354584925 9814632949612425335 14369500675150417371 17296016548268101904 17544848171062213102 758943006316697415 2590510334692552880 8559943309697104629 14707927016174268554 8726563871105227510 14154996620097879487 8923169277697756224 6438845814674661481 17385091210794300194 4857046005476936200 3229889212895227515 6932693515695276003 14349443346685782636 15835282152060163846 8036382085163246225 184502456611055059 330920025736984234 476288569327452408 2795408429686649448 5127670692791818288 15510254100562122315 6985510034356241891 2519180081437778755 771966854235397163 985619580701063159 9131804083182330763 14396429079335665382 3818964652834020177 5909930588725298788 9417111424874730967 770824914475213425 12727658641796205697 4818221517033542870 426469484339931177 15556012155127076132 3528614234784040265 3001495713591464577 7159138988842221358 13973265336214722606 5506446597320602953 3178031360801799026 11318329205457774799 10755106802139861342 1297348368403353484 11608264458639855950 4202744338343101829 18187054891917876172 17576006613946509018 11937049869051330987 3222352245266414937 6181238010842993927 15851192139677704711 7031442611893334353 8792480974186556871 10730817082714340282 7762660590840760618 4297387441933883452 16073476749054169425 8031647044606527919 4998133435654087201 17208719177056310259 7710383907683071381 14525246550604321730 17094011617839169521 11785250042614952707 4758162550919641199 80654141530225775 14031908105879613390 15629734505861583627 17363592351773084701 1837371902901590560 1699722807217818461 9669702591557475813 9565905885925978466 3925978225101600908 3753505819300718115 11203329841058206855 16524691309016844755 5384100434861817098 9203875322211053270 7290429219268272997 18176516735600223943 1845186802116228169 12956233858861403085 13903497870902827315 15242603917403383070 1066649230635340495 1055228108267597513 5846380703672200050 7225021286085501762 10388530481101562029 12654518375318044733 887117229216919326 17575779902096004507 4107442864159100086 12575733387557909919 1476878801546701903 8175716225676907458 10260082935652008238 5184913506075148582 16952886173816543691 1055635265176405087 2915071110618353218 3071650854797169027 16050585465172857205 16506773973501542114 1807811689733279041 11207592043284472058 17165345501689818969 15019473328259938227 9719186267819577982 16509082834726996966 16733223404115385630 3687304138302525382 8452660232212803995 4574500530032876840 6279187081938545892 14085419891895934980 8995318203485360649 2209415533039460020 17190365439345103393 8989858273262695223 10286441221343762974 3082478448089509912 17601045418539937298 17374170296019964059 7480455906995520649 8230454255328403029 5175957795012346129 9703637654068112628 14736213206158542441 8681764377774944203 2188185836329654361 834363735191912532 27196330025776088 9695390936647763070 15883871625151689202 9151370871274529116 16292951472278237035 16553694523913129323 11995310836279138115 9107725987590564590 3886505072405761456 17284344312286614683 13196654635874920159 14985433935968473908 14533529422087665108 441102076473524470 17436103717528570958 11478067460273004095 16938265395581734624 7266027426554220741 1837165267694112183 12742294337446918239 4148077689351136497 9078798375237264986 10844185280142313802 9339922107460652945 11855838938155229653 4142953261235194833 3038357733418540806 11797223881650541160 16310215646172011632 2637916982526431347 5077047828322273823 12077626942361642704 3777404148923645320 7184131068491803804 17256786248948527213 12225420927437293808 56555310214634103 12050063203421750805 13784641413666071234 17578169646765147618 4076195114352788494 515600874859229573 2478658339116353730 12076431180711002922 228
next_genome_id: 10100
next_species_id: 249
threshold: 6
innovations:
  next_node: 16
  next_innovation: 34
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [0, 12, 26], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [1, 15, 32], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 14, 30], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [3, 13, 28], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 7, 21], [10, 5, 23], [11, 7, 25], [12, 6, 27], [13, 6, 29], [14, 7, 31], [15, 5, 33]]
  splits: [[0, 5, 10], [0, 6, 12], [1, 5, 15], [1, 7, 11], [2, 7, 14], [3, 6, 13], [3, 7, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5704946237063373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2173315838881521, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0857920760100108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6068164552124361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.064791061915502, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8451618734594688, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14084043656411066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47105069895466306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3316889139549881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9958780887511905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7352036458642126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.869913343332771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2062880028848388, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.388022577245838, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.972384137387799, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12343893337767264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0317020313667187, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6664358132569179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2890624652909661, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5495037071319862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5456010421267565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07873212335250523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30932645756760396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46904872102311773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1798942593895, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8244778008121649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5704946237063373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25353147843947627, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.031186800359729, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24937676895469868, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41925642149758546, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3468809990640096, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4707087581770277, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1924515392038415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3063610507630758, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0470680523585354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33526441850004485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4176371815700305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5943267625971345, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2039172324510854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4278671349175647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5798834906880723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6269488952679383, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0299328140424704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.833701944651463, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8114237028022115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9146642535998184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41812125970358305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6060262480648607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7972953132112517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.558303347728264, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8326601235193805, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8126610754898129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9740023258645487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7642777000268084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9500929336069301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5508326274920634, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3852208309445144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.9271653389094223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11223071599945944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1153610894909889, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.572730891683143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7916186970053519, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.125264964760047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3585297033947403, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2714421198404855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06292842284152712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26689513859117336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2389355110641491, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5989535918484432, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7213744119774304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1097493385890305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6802367844994793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5961974681305255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6541467485446728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6041427143834013, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.495492460035996, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.652703208426512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8000329592056499, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6664358132569179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2218355579503208, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09360894879885853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.717736058354821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17586928829738524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0043961628640194, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27461535215578636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8210763825825661, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.337900514426849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.8220237467728495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11223071599945944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.572730891683143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7749026722768153, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6068164552124361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9365634973227106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.67412890635756, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17236205261933052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46904872102311773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.016405438002054074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3602359606435361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0000362848147297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3981309148478498, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2777939136785, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06819893368936636, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7216063214521966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.295434234772445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5366487870076524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.006442924434141295, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5550293208849837, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1924515392038415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0237250355723069, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7958351108890322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06292842284152712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.003407767522420474, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726810774571927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7717236331236461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38311003178897307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5508527754859169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5961974681305255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6541467485446728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.388022577245838, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.495492460035996, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9197681419016508, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8000329592056499, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2062984172362547, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2890624652909661, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09360894879885853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.717736058354821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17586928829738524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7068716504228827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17236205261933052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2767692685624017, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46904872102311773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45795204997962574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3602359606435361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0000362848147297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8244778008121649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06819893368936636, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.691397359412997, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.031186800359729, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.079484641410653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24937676895469868, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13926171370099072, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4314650199628387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1924515392038415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9319633720873073, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2714421198404855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06292842284152712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46904872102311773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45795204997962574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3602359606435361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9407640048251211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5508527754859169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5961974681305255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7097184045222437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.388022577245838, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.06921122731385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.652703208426512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.079484641410653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6664358132569179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.219762694422925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7355236421411145, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17586928829738524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7125078107721958, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17236205261933052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4304598341018525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45795204997962574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3602359606435361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0000362848147297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8244778008121649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35747010146380354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06819893368936636, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.5012274535251295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.031186800359729, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.079484641410653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24937676895469868, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4032930453567341, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4314650199628387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9275332766398596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9319633720873073, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17236205261933052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4176371815700305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5943267625971345, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5354149163025869, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2220949415444978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8244778008121649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8680883478460284, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0299328140424704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3806549102750174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0833599890112446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9146642535998184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4669550080510809, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4032930453567341, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1926909650376127, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1924515392038415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.348030026116675, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06611946716020388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3865454513165333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46904872102311773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3169520150360271, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3704755865681194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0000362848147297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8244778008121649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5409576574711427, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7104804250761458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5992683753876067, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.657518182734657, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3374056582183753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6060262480648607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4314650199628387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1924515392038415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4710222404921227, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2927175641719124, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06292842284152712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.008164143986415295, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3316889139549881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4154989826263902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32020088342550523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9995065975463324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31986297483756254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9906861280588994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.388022577245838, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.257832632061483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.652703208426512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.351444276309779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8448390394579297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08362922466904232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5456010421267565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17586928829738524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7890924062564122, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0753387792590174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33526441850004485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.45790961921060025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4672010031624423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05433298991124488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06207915566091082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3142222133665324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.2236014140444595, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.71754997384259, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8114237028022115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6060262480648607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1926909650376127, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4710222404921227, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2714421198404855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23840622573102344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5051767074000941, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726810774571927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7717236331236461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38311003178897307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5508527754859169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5961974681305255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6541467485446728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.388022577245838, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.495492460035996, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.652703208426512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3919761588413915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6069684972962848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5060449779255802, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09360894879885853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34478579445540924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17586928829738524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2714421198404855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8036651390196043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.808385554688767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.011223011869720079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16867682428364839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43627374995173973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8553074555243685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5704946237063373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.388022577245838, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.495492460035996, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.11039553353099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2563728931088184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0953548142569601, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.717736058354821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17586928829738524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1954580349372701, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31714780496484823, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5704946237063373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2173315838881521, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.64858672557218, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5410025422670385, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5326623296710169, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6068164552124361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1747465121181722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0848949712110678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38438984624110395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49267444115847736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4154989826263902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04878071059687977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36989303038109855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7067565059536656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20707865691184257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17373362453492752, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.917819871744167, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0591662811384453, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3145717007947513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.253154033963157, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2763117223826053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5269423994428785, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5030016604325014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.364991019129549, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0118316551900457, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9162996099972682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06611946716020388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.079781657583105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4845240755476343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1856705998284867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7290149370416512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7104804250761458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2173315838881521, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.583487644305299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8114237028022115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03898444012526836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5073860570558203, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08998962415841616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7712140159854755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8407561820344509, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.466522592216679, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05850756595110357, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.5549690567375634, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11223071599945944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.406111433263476, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.67412890635756, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.229784014564509, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6249381893121795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1890398147331833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17253335614587798, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6582425466678099, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7352036458642126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31986297483756254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2772725167004941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.241586933955917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.542248905563834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12343893337767264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0411339845431473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8726701928207664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8448390394579297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5495037071319862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5456010421267565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45517047155999973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.649637150253036, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9162996099972682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06611946716020388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4771513225556068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3182603381952336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4423056668842134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6979188151748004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1856705998284867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7290149370416512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3156068287211533, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7562268094068101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.583487644305299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.789093866085597, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8114237028022115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.242832323143883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35030862402455215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08998962415841616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45517047155999973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4710222404921227, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1747465121181722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4588870261135436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18592029761745077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4176371815700305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5943267625971345, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.828346670752391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05433298991124488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06207915566091082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20707865691184257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17963843413077996, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.312561591351338, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3105230441211813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.171281668897108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9146642535998184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2763117223826053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5269423994428785, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8821448312899778, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8051542101904142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3632482761476985, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6165430988647884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33526441850004485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22805468837937137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4176371815700305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.011223011869720079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.828346670752391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05433298991124488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47637057405192573, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0299328140424704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7889164732336058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0596889128851654, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8448022932674014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8433394880971261, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1926909650376127, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3642155377822285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0525806743171484, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8941106225540078, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8036651390196043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3594936025759987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04625214967722455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05347938089647064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3852208309445144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.76112762727304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.572730891683143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8433394880971261, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6068164552124361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5382926643052155, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0525806743171484, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.025874224892079578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17236205261933052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46904872102311773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8900122919426261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10359475728920375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0000362848147297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.546619218547494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19399434686510597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9566754068307133, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.241586933955917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.542248905563834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8875084878953041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.079484641410653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8726701928207664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9243578404938737, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4314650199628387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7625752914571081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9319633720873073, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2362732169034685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7515043498231604, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3852208309445144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.76112762727304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11223071599945944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1797771011041787, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.572730891683143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6068164552124361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9365634973227106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.67412890635756, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.605991341082755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8451618734594688, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10229867173366047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28468964927888285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3316889139549881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.010675585667989207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7352036458642126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.187664511060549, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.795156897639047, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.257832632061483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8448390394579297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5495037071319862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4942089841544912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.649637150253036, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.807296095058896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38311003178897307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8210763825825661, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2826137937674928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3852208309445144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.76112762727304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11223071599945944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9763575857994697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8448390394579297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5495037071319862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6068164552124361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9365634973227106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9319633720873073, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8913726902547958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13953268153599607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.205763312785749, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5704946237063373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23132007759937864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.76112762727304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11223071599945944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.814717037719071, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9296723253589032, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6068164552124361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.67412890635756, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2315242032898308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06292842284152712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2851901798519028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0236603720072068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4423056668842134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6979188151748004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7788479780429258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0718026901867403, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10189869967918697, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6552150354397004, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.241586933955917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.5812033091554785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.769900384862074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.146959480741695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8726701928207664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8448390394579297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5495037071319862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4314650199628387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5439028434328343, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.42129536044877935, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6165430988647884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8036651390196043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.873532398000823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.011223011869720079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.850210891849826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5704946237063373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9065573822707078, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0237381868316837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0689538864547572, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2563728931088184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8433394880971261, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7451596623158192, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0525806743171484, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6165430988647884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.42244717139066973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8036651390196043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09478733342210127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.011223011869720079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1749883131136458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32020088342550523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.636775195263272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.209516223977384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14259810211865503, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9065573822707078, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0591662811384453, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.847622602276879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7325402867587588, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22344453545541357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8433394880971261, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9451405161303477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.25866312121622875, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0118316551900457, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2714421198404855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06292842284152712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726810774571927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7717236331236461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14532394371671875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0392055166140555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5508527754859169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5961974681305255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6541467485446728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.388022577245838, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.495492460035996, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0233197993618193, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8449578232304176, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6664358132569179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7331274422056264, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09360894879885853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.717736058354821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17586928829738524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2714421198404855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06292842284152712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726810774571927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7717236331236461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.289874293636166, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9993817072235918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5508527754859169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4924474881008014, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9169904062630616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5110788670156574, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.495492460035996, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.818886984219229, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.551902433160561, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0964499713953897, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2890624652909661, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5626142065577096, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1884122990178998, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17586928829738524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.025874224892079578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12330986225478968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2851901798519028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18156209787532962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8900122919426261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6979188151748004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.00863429009696158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5508527754859169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.055589929826218354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35111678712218625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.241586933955917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.99032584284898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8875084878953041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.817177970284899, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8726701928207664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8669966117017589, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09889108593446316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.331357700256888, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23587034165542026, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9162996099972682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06611946716020388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2851901798519028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3182603381952336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4672010031624423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6979188151748004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.525393966134519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7290149370416512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7104804250761458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5992683753876067, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.583487644305299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8875084878953041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.817177970284899, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8726701928207664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35030862402455215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9915567955172735, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8323645999190783, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23587034165542026, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1747465121181722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1075408116088585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47561050378372083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5943267625971345, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4154989826263902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05433298991124488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7352036458642126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31986297483756254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47637057405192573, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0299328140424704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.833701944651463, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8114237028022115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8448390394579297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17080487346771023, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1926909650376127, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8051542101904142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.348030026116675, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.229784014564509, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8451618734594688, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7684095021284267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.578905282484852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32020088342550523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5704946237063373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.795156897639047, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.97503660017446, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12343893337767264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3728191450241254, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.38477116568344405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6345351025483543, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3673672913269352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8594607389690851, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17236205261933052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5916094312873399, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46904872102311773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0812597899195087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2823792593347288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9379380613102332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04051778700798825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34094348785878936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20707865691184257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06819893368936636, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.544526740365522, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38624887572747424, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3145717007947513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24937676895469868, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4032930453567341, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8821448312899778, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1924515392038415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0118316551900457, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4612120377065415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.011189912405176708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6505501454834475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.009282662513665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4423056668842134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0738813421568771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5508527754859169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.30620808582451836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.241586933955917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2511492767284986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0157056553456316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.242832323143883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35030862402455215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7227282742946853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45517047155999973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0525806743171484, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1747465121181722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33526441850004485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5632145661982488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2360328619426464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9719837067847874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20948104055669697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5212181354485408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47637057405192573, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.388022577245838, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.833701944651463, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.652703208426512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.362325379792659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4310323804211022, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41812125970358305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09360894879885853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1926909650376127, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17586928829738524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.348030026116675, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1747465121181722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08654358061643971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4176371815700305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49267444115847736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2794578918900639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05433298991124488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06207915566091082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.217171307506453, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0299328140424704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.917819871744167, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8114237028022115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9146642535998184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16524204275859744, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.555412654534876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6998521091664416, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8051542101904142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.348030026116675, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2315242032898308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21223233072214787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726810774571927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7717236331236461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38311003178897307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7557361726051193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6138829104596508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2871949031868819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5811452238209436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.495492460035996, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.769900384862074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1682095858091506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9518605835062142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6840062654125377, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5495037071319862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.717736058354821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17586928829738524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.00703136938612503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4864755047016147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8869031580352497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9783720893742975, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5499822130709258, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.76112762727304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11223071599945944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.572730891683143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6348497287075994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6068164552124361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9365634973227106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.67412890635756, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5182577310422751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7824624966374372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8900122919426261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6465324928860497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22063392023738057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19399434686510597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2772725167004941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3852208309445144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.9664990747387048, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8875084878953041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5847759079141335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.572730891683143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.030400879520897428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09889108593446316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5274704336440945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.67412890635756, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1747465121181722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18592029761745077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07629504228840572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49267444115847736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4934052153397628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32020088342550523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06998875168542662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20707865691184257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4764790088910611, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.917819871744167, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0591662811384453, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3145717007947513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4578885024705228, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2763117223826053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3368398764165157, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.486904912987884, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8172755550547811, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0118316551900457, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4612120377065415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11028788399883141, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2851901798519028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18156209787532962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8900122919426261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10359475728920375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26431274781053954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5593666088662167, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9153267862610148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.241586933955917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.793112154795501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8875084878953041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.817177970284899, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8726701928207664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0321154979009517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8669966117017589, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09889108593446316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45517047155999973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6112533519797398, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6165430988647884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8036651390196043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6774124535896646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3922078122686864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34637425137354994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3272136166841304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5704946237063373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.262874926779168, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.665655051252617, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.11039553353099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40409989903064153, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8433394880971261, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7227282742946853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0525806743171484, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2205280058211518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17236205261933052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6881114790345431, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726810774571927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7717236331236461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3602359606435361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0000362848147297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5508527754859169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1329211110628803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6541467485446728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06819893368936636, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0699284270568177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.20496897142509152, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6664358132569179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1746879079559908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.717736058354821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10338250770884372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9319633720873073, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.946828332431417, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.828346670752391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05433298991124488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47637057405192573, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3852208309445144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.833701944651463, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0931920142786016, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8114237028022115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9146642535998184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.572730891683143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6068164552124361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8051542101904142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.976815775192835, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4321120623572496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2043486295717963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8407073383148184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8210763825825661, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0973467220006123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9697514744875394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2173315838881521, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4898127389873719, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4626752101532543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.572730891683143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7019429512029953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.216124871242376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.67412890635756, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9162996099972682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4961166169559337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9757474324603751, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2726011184474477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7104804250761458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2173315838881521, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09781257112451591, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8114237028022115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.535128452254903, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0499849768099338, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9440177566504211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4710222404921227, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2714421198404855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06292842284152712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8036651390196043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726810774571927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.011223011869720079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1259304026095321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5508527754859169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6541467485446728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7903466766243316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.495492460035996, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9121394930859482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8000329592056499, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6664358132569179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2890624652909661, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09360894879885853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7227282742946853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17586928829738524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2714421198404855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06292842284152712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726810774571927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9830335763255797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38311003178897307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5508527754859169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3406701109428558, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6541467485446728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.388022577245838, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.495492460035996, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9535879818120563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8000329592056499, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6664358132569179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2890624652909661, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09360894879885853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6655224361788226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3220848039580184, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9646636131792039, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2644864293474609, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3097164816868219, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2851901798519028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2300887629177844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4423056668842134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6979188151748004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14947019785397797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07821514673939112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2584528508556996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6552150354397004, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.860337189089029, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.989008414785787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8875084878953041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.216009268999769, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8726701928207664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.242832323143883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7387603954105462, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1517545644870417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45517047155999973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23587034165542026, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.642671669652885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4176371815700305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49267444115847736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.828346670752391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16318911419993726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04051778700798825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20707865691184257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27088948874657726, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.868921880992357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0591662811384453, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8114237028022115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9146642535998184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41812125970358305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6060262480648607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8821448312899778, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.160341755722392, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0118316551900457, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6165430988647884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6336584224775001, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45645335901962614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.873532398000823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7387548556892873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.00625038657870336, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07824084594255076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9304366957606816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7695659245333704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0966231139555993, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9763575857994697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3396351810871154, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.622848910940991, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7670959407287631, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7227282742946853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9534168857071321, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2315242032898308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8451618734594688, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18393780349593905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14459312327368656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4154989826263902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09672191128804192, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7352036458642126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9304366957606816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9906861280588994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.035925255209822, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.836087123165516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7402665711927087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9763575857994697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.106804613089646, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8448390394579297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5495037071319862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7399750776807401, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8166865228229988, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1747465121181722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33526441850004485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11072138124261288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4176371815700305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5943267625971345, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2645776440419645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05433298991124488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06207915566091082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9631752729872138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0592392623609093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.833701944651463, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3431304015292325, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8114237028022115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9146642535998184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.040999097496799974, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3210233448907736, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6567343434758373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8051542101904142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.348030026116675, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17236205261933052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8167214328866803, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6021171457163716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3602359606435361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0000362848147297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8244778008121649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06819893368936636, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.031186800359729, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7833775832098406, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04730562972235822, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5124800844922264, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4032930453567341, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07384143029627777, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1924515392038415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9319633720873073, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4672010031624423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1856705998284867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7290149370416512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3852208309445144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.583487644305299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3988976406800344, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6060262480648607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22309714960834914, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7225965870680957, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.666297839334598, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6564593681461447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4447787200153749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3316889139549881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18742484401835124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7557361726051193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8244778008121649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7098385958833262, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6159539883617227, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5811452238209436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.403252302688494, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5894338182572632, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.11039553353099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4283271392417519, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5495037071319862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7227282742946853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0525806743171484, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2714421198404855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8321822049073431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19113418541667304, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0587831066068512, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38311003178897307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1223683033365307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3962973132504497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3120023680295803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.769900384862074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8000329592056499, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0196373605634674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2890624652909661, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09360894879885853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.717736058354821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9319633720873073, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.229784014564509, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9323461267988113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11165799997429543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6809521585232325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.43457744438314694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27014528078560784, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5958462680346042, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12343893337767264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0317020313667187, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05575649189258258, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5456010421267565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4937499843246618, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9162996099972682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33526441850004485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20414473249524323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1414223363600713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5943267625971345, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9475652414159116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05433298991124488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5069697995501196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47637057405192573, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6649801514913283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.646607382690506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3285065209375504, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7435249972633143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7527385683960317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8169460093996725, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08998962415841616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8051542101904142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7779855264264546, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.025874224892079578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.586361064048537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31949016528382046, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5704946237063373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.241586933955917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0857920760100108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4822849222646182, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0810311417427718, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.26173662064088654, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7730195007707263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4154989826263902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32020088342550523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4175424528907996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.384946754554339, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3852208309445144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.265827931116667, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06796332075364055, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2793412477449886, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.253154033963157, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2763117223826053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5269423994428785, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8821448312899778, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2130824306925883, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.67412890635756, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2714421198404855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06292842284152712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4809185513472698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726810774571927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4672010031624423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1856705998284867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7290149370416512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5961974681305255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8019278868111277, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.286163597597022, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.7747543518992135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.618485768161584, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7730202583144352, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5119417650187326, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4046676820548307, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3331717636076134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08998962415841616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4710222404921227, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4542971431759586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15727113189325545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726810774571927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8006943899383023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38311003178897307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2108517057460867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5508527754859169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5961974681305255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6541467485446728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2173315838881521, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.530160789353642, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0857920760100108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8000329592056499, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6664358132569179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8606547723409825, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.717736058354821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.025874224892079578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7087300474635952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2851901798519028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0236603720072068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3316889139549881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10359475728920375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8244778008121649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9304366957606816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2772725167004941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.241586933955917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.684977357119239, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.41077929896155707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3391986285379938, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2097177379076989, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.35255521480000285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2961579071154359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3367615090104943, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4612120377065415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06292842284152712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6979188151748004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.525393966134519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17891676587217797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6552150354397004, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2173315838881521, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.309069649471998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8834144671141815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8726701928207664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.242832323143883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35030862402455215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5690449950678012, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23587034165542026, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.359084811387136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8451618734594688, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07629160672481515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6316959767592887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4154989826263902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34455584503057535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8792036558671554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31986297483756254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9906861280588994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.795156897639047, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.700532744534758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8875084878953041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.47457561066735154, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8669966117017589, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5456010421267565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.42220785935187194, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6112533519797398, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.41886167406276525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6203626962039681, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918628167761444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5704946237063373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2173315838881521, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7844592099656003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16058444894237572, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6068164552124361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.991884831168981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.01917724050791858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7018598460453953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24612617011199595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6266087812464872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9949140324340968, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7290149370416512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4476455172537006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7104804250761458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3852208309445144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.583487644305299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11223071599945944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3648753448411002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7324204531044307, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6068164552124361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4710222404921227, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6165430988647884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7087300474635952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2572046031682167, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.301597480406436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.011223011869720079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10359475728920375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22063392023738057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8207461586075133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5704946237063373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4078627818965934, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.111770516787236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8875084878953041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1658281207291425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.11039553353099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5035686979540042, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8669966117017589, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7227282742946853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6112533519797398, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7141663487224692, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10183762578580913, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2851901798519028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5505929014294295, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45795204997962574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0026884903526139675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10137200252768229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19399434686510597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2772725167004941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06819893368936636, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8875084878953041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5962680050144398, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24937676895469868, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9000111975472027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09889108593446316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45517047155999973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0101212314927928, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2133629042821037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06292842284152712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2851901798519028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3182603381952336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4423056668842134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23699146557804368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06757000071887798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7201896148352687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3064907730150157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5274536025709535, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.241586933955917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.989008414785787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8875084878953041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.817177970284899, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8726701928207664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.242832323143883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35030862402455215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1517545644870417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45517047155999973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23587034165542026, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.025874224892079578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7087300474635952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726810774571927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41942155046871177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10359475728920375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.601076724026614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22063392023738057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8716052963129599, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.032517060363341344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.241586933955917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.542248905563834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.652703208426512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8000329592056499, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6664358132569179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05994929441003849, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.717736058354821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17586928829738524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5045329775372907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06611946716020388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4256389726386745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0796744332302435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1856705998284867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7290149370416512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7104804250761458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5992683753876067, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.583487644305299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0404506895818546, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8114237028022115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6060262480648607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6631085840003067, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4710222404921227, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7558128564685394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8210763825825661, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04051778700798825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3852208309445144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.917819871744167, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0591662811384453, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2434148597343984, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4565976752602257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8808015144516678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0863743561539385, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9229345633071282, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.67412890635756, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6165430988647884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1108449516009062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6683170454141493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.873532398000823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.011223011869720079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1854035001517242, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7847147051284133, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9065573822707078, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.11039553353099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2563728931088184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.21086164263264828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7227282742946853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5293332766682511, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0525806743171484, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.40438291933777804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8740236169763022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.024396092793452784, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.011223011869720079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.033623287902243504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5704946237063373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2173315838881521, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.8337657546299853, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.11039553353099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18092341216129915, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6068164552124361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4995327991605527, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06611946716020388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4251677221201664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0415205630085318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7733172790776501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7104804250761458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2173315838881521, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6040928247325752, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6068164552124361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.25025856706365907, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4710222404921227, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3911244098476951, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8451618734594688, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.008164143986415295, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.735194424449916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4154989826263902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32020088342550523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6426405125803956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1232511194071546, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20707865691184257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.795156897639047, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.257832632061483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0591662811384453, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3145717007947513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.253154033963157, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8448390394579297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5269423994428785, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5456010421267565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.649637150253036, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9249778322958953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33526441850004485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18156209787532962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8900122919426261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10359475728920375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.30729615635183805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22063392023738057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19399434686510597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2772725167004941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.7756372980429185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.711337438848804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8114237028022115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7535933232753627, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41812125970358305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8669966117017589, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.7396234597334614, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35044578329044296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2654887512373316, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9494706759783423, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25414912407629453, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4251677221201664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5817617455111614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1856705998284867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7104804250761458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5992683753876067, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.827993789232718, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.157393953724973, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6068164552124361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9824633436852688, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7317473591698955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06292842284152712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726810774571927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.559835054776262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3223224754390196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6541467485446728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3852208309445144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.76112762727304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11223071599945944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3919683383500612, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2890624652909661, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.717736058354821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.384172765899638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.025874224892079578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2851901798519028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6610291606903529, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22063392023738057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7091953118742047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3852208309445144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.76112762727304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11223071599945944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.572730891683143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15781530401626703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9365634973227106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6112533519797398, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6165430988647884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4529266999271926, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.650591304161001, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08100826855463583, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.510408299990589, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.396819074797386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30984095237437526, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2820365344316896, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.579296004431689, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29577059742138967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8536035151058406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0525806743171484, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.025874224892079578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7087300474635952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18156209787532962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3316889139549881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38311003178897307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6044159945631995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8244778008121649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9304366957606816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2772725167004941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5811452238209436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.542248905563834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.769900384862074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4492784558885892, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5495037071319862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09889108593446316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45517047155999973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7474860415210116, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9162996099972682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1856705998284867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34324946708085724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.238168534135951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3852208309445144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.25417636794974485, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6003915710271686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08998962415841616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9365634973227106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4710222404921227, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2315242032898308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17236205261933052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48066179545332843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0236603720072068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45795204997962574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6534197778459043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7557361726051193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8244778008121649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4170235037889238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9879485231583904, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.079484641410653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7066537957389604, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4986855313781563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10561138739708764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9319633720873073, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.229784014564509, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3946602457521404, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.008164143986415295, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.39956228719483755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4154989826263902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32020088342550523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7352036458642126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31986297483756254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9906861280588994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.795156897639047, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.257832632061483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10081925972568624, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0317020313667187, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8448390394579297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5495037071319862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5456010421267565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6730100367656939, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.649637150253036, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.466732242064143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8157346155235587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48101372769093065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5704946237063373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2173315838881521, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0857920760100108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6068164552124361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08664392800759751, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.229784014564509, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06292842284152712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15236271181883737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3316889139549881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6979188151748004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12901893028737826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5508527754859169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3064907730150157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5087460604132279, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.002689325197452, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.257832632061483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8875084878953041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0317020313667187, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8726701928207664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.242832323143883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5495037071319862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1517545644870417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.311799411024516, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23587034165542026, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4612120377065415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.011717298339015629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4202749833724815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.521194259004171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4423056668842134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6979188151748004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5008615660313109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5508527754859169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3064907730150157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6552150354397004, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3960711647671469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.989008414785787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2953049046228263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.070904366950366, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8178140957844672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.242832323143883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34272515566745737, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5993032223297496, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1330104302914042, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23587034165542026, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06292842284152712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2851901798519028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16327120164704778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.525393966134519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5508527754859169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.025202957577963314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6552150354397004, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.035243432524022, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.76112762727304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11223071599945944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.817177970284899, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.242832323143883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1517545644870417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45517047155999973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.67412890635756, enabled: true}
species:
  - id: 20
    best_fitness: 0.11226952566826745
    last_improved: 13
    created: 10
    members: [10000, 10002, 10006, 10007, 10008, 10009, 10010, 10011, 10013, 10015, 10016, 10017, 10018, 10020, 10023, 10026, 10027, 10028, 10029, 10032, 10033, 10035, 10036, 10037, 10038, 10042, 10046, 10047, 10049, 10050, 10052, 10054, 10055, 10056, 10057, 10062, 10063, 10064, 10065, 10068, 10073, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10083, 10084, 10085, 10088, 10090, 10091, 10094, 10096, 10098]
    representative:
      id: 9946
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.42662733251848983, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.029467111931381754, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.860637318985587, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6998006831046955, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.0664843721809865, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.038729813419213666, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.06207915566091082, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9304366957606816, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9065573822707078, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -4.917819871744167, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.8000329592056499, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6222761855110926, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.3205445487723208, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5282304625255854, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.23587034165542026, enabled: true}
  - id: 234
    best_fitness: 0
    last_improved: 95
    created: 95
    members: [10004, 10014, 10030, 10031, 10034, 10053, 10059, 10060, 10066]
    representative:
      id: 9966
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.4952341049463178, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.088577035726752, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3602359606435361, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3102938677497008, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0593429065966211, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7710329151333367, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.18440168705571325, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.7234461467247146, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.577685668513509, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.8517596288474336, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.4378500860677771, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8706122740822798, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.4677184726590224, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6986030111255934, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9365634973227106, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5326915022468661, enabled: true}
  - id: 235
    best_fitness: 0
    last_improved: 96
    created: 96
    members: [10022, 10024, 10040, 10041, 10048, 10058, 10069, 10082, 10086, 10095]
    representative:
      id: 9962
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4672010031624423, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.21141792077597749, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.3017141572673454, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.10760968260765313, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0593429065966211, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4389353023954136, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3852208309445144, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -4.968277340922261, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.7972949817019828, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7770724280690933, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8706122740822798, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8555285409112876, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9211451199403771, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5326915022468661, enabled: true}
  - id: 237
    best_fitness: 0
    last_improved: 96
    created: 96
    members: [10005, 10070, 10071, 10087, 10089]
    representative:
      id: 9982
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1141243452661724, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7689710676010069, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5555531875889126, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6351591960383703, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.9206692356749322, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.04170487338461, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.76112762727304, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.652703208426512, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.7391902824976455, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6664358132569179, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.4092585769645171, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5276490647518154, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.717736058354821, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9365634973227106, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 238
    best_fitness: 0
    last_improved: 97
    created: 97
    members: [10003, 10012, 10025, 10044, 10061, 10097, 10099]
    representative:
      id: 9980
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.11945605095052914, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.874041167415471, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3335253313371121, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.5943267625971345, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.828346670752391, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.05433298991124488, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5555531875889126, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0248901514766615, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.47637057405192573, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.9919503993673309, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -4.683509452017522, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.821102876553237, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.0241874932532906, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6664358132569179, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.43717605276904825, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5991888668964492, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.717736058354821, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.14280278295234639, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 239
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [10021, 10074, 10093]
    representative:
      id: 9964
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4672010031624423, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3602359606435361, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.10760968260765313, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.40822636220603625, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.13939214748964468, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.76112762727304, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.577685668513509, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.8517596288474336, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.30658770416540737, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.057878202567733, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6986030111255934, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9365634973227106, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.8437420136321636, enabled: true}
  - id: 240
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [10045, 10051, 10072, 10092]
    representative:
      id: 9950
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8975887053350652, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6954215318166236, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8338531852989017, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.0236603720072068, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3316889139549881, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8244778008121649, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.3164500548006083, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6077989929260519, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9641782470072431, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.769900384862074, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.079484641410653, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.0960203533396442, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5495037071319862, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4314650199628387, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8908499539592538, enabled: true}
  - id: 245
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10001]
    representative:
      id: 10001
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.064791061915502, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8451618734594688, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.14084043656411066, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.47105069895466306, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3316889139549881, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9958780887511905, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7352036458642126, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.869913343332771, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.2062880028848388, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.388022577245838, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -4.972384137387799, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.12343893337767264, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.0317020313667187, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6664358132569179, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2890624652909661, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5495037071319862, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5456010421267565, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.07873212335250523, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 246
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10019, 10039]
    representative:
      id: 10019
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1747465121181722, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0848949712110678, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.38438984624110395, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.49267444115847736, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.4154989826263902, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.04878071059687977, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.36989303038109855, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7067565059536656, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.20707865691184257, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.17373362453492752, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -4.917819871744167, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.0591662811384453, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.3145717007947513, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.253154033963157, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2763117223826053, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5269423994428785, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.5030016604325014, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.364991019129549, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0118316551900457, enabled: true}
  - id: 247
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10043]
    representative:
      id: 10043
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1747465121181722, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.33526441850004485, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5632145661982488, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.2360328619426464, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9719837067847874, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.20948104055669697, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5212181354485408, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.47637057405192573, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.388022577245838, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -4.833701944651463, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.652703208426512, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.362325379792659, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.4310323804211022, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.41812125970358305, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.09360894879885853, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.1926909650376127, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.17586928829738524, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.348030026116675, enabled: true}
  - id: 248
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10067]
    representative:
      id: 10067
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9162996099972682, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.33526441850004485, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.20414473249524323, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.1414223363600713, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.5943267625971345, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9475652414159116, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.05433298991124488, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5069697995501196, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.47637057405192573, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.6649801514913283, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -4.646607382690506, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.3285065209375504, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7435249972633143, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.7527385683960317, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8169460093996725, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.08998962415841616, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8051542101904142, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.7779855264264546, enabled: true}
champion:
  fitness: 0.11226952566826745
  generation: 13
  genome:
    id: 1378
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5704946237063373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2173315838881521, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0857920760100108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6068164552124361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
history:
  - [0, 1.8114274215610264e-62, 1.8114274215610263e-64, 1.802347527683659e-63, 0, 1, 4, 6, 20, 0]
  - [1, 1.8114274215610264e-62, 1.8114274215610263e-64, 1.802347527683659e-63, 0, 100, 4, 6, 20, 0]
  - [2, 1.8114274215610264e-62, 1.8114274215610263e-64, 1.802347527683659e-63, 0, 200, 6, 6, 20, 0]
  - [3, 1.8114274215610264e-62, 1.8114274215610263e-64, 1.8023475276836588e-63, 0, 317, 6, 6, 20, 0]
  - [4, 1.8114274215610264e-62, 1.8114274215610263e-64, 1.8023475276836588e-63, 0, 417, 8, 6, 20, 0]
  - [5, 1.8114274215610264e-62, 1.8114274215610263e-64, 1.802347527683659e-63, 0, 500, 11, 6, 20, 0]
  - [6, 1.8114274215610264e-62, 1.8114274215610263e-64, 1.802347527683659e-63, 0, 600, 12, 6, 20, 0]
  - [7, 1.5727384304881115e-95, 1.5727384304881114e-97, 1.5648549801904515e-96, 0, 760, 10, 6, 20, 0]
  - [8, 1.5727384304881115e-95, 1.5727384304881125e-97, 1.5648549801904486e-96, 0, 810, 11, 6, 20.01, 0.01]
  - [9, 1.5727384304881115e-95, 1.5727384304881125e-97, 1.564854980190448e-96, 0, 900, 9, 6, 20, 0]
  - [10, 7.457281635742563e-81, 7.45728163574258e-83, 7.41990154252974e-82, 0, 1023, 9, 6, 20, 0]
  - [11, 8.733039646571254e-37, 8.733039646571253e-39, 8.689264736092444e-38, 0, 1124, 8, 6, 20, 0]
  - [12, 8.733039646571254e-37, 8.733039646571253e-39, 8.689264736092444e-38, 0, 1226, 10, 6, 20.02, 0.02]
  - [13, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984538, 0, 1378, 8, 6, 20, 0]
  - [14, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 1400, 2, 6, 20, 0]
  - [15, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 1500, 4, 6, 20, 0]
  - [16, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 1600, 4, 6, 20, 0]
  - [17, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 1700, 6, 6, 20, 0]
  - [18, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 1800, 6, 6, 20, 0]
  - [19, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 1900, 10, 6, 20, 0]
  - [20, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 2000, 6, 6, 20, 0]
  - [21, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 2100, 10, 6, 20, 0]
  - [22, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 2200, 6, 6, 20, 0]
  - [23, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 2300, 10, 6, 20, 0]
  - [24, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 2400, 7, 6, 20.01, 0.01]
  - [25, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 2500, 10, 6, 20, 0]
  - [26, 0.11226952566826745, 0.0013646603988098714, 0.011403371384558212, 0, 2600, 4, 6, 20, 0]
  - [27, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 2700, 4, 6, 20, 0]
  - [28, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 2800, 7, 6, 20, 0]
  - [29, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 2900, 11, 6, 20, 0]
  - [30, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 3000, 4, 6, 20, 0]
  - [31, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 3100, 7, 6, 20, 0]
  - [32, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 3200, 9, 6, 20, 0]
  - [33, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 3300, 9, 6, 20, 0]
  - [34, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 3400, 9, 6, 20, 0]
  - [35, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 3500, 7, 6, 20, 0]
  - [36, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 3600, 10, 6, 20, 0]
  - [37, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 3700, 8, 6, 20.02, 0.02]
  - [38, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 3800, 6, 6, 20.01, 0.01]
  - [39, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 3900, 3, 6, 20.08, 0.09]
  - [40, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 4000, 5, 6, 20.05, 0.08]
  - [41, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 4100, 8, 6, 20.1, 0.09]
  - [42, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 4200, 11, 6, 20.17, 0.12]
  - [43, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 4300, 14, 6, 19.95, 0.07]
  - [44, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 4400, 11, 6, 19.9, 0.07]
  - [45, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 4500, 7, 6, 20.04, 0.05]
  - [46, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 4600, 10, 6, 19.98, 0]
  - [47, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 4700, 10, 6, 20.01, 0.01]
  - [48, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 4800, 7, 6, 20, 0]
  - [49, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 4900, 6, 6, 20.01, 0.01]
  - [50, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 5000, 3, 6, 20, 0]
  - [51, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 5100, 7, 6, 20, 0]
  - [52, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 5200, 6, 6, 20, 0]
  - [53, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 5300, 6, 6, 20, 0]
  - [54, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 5400, 5, 6, 20, 0]
  - [55, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 5500, 5, 6, 20, 0]
  - [56, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 5600, 7, 6, 20, 0]
  - [57, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 5700, 11, 6, 20, 0]
  - [58, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 5800, 7, 6, 20, 0]
  - [59, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 5900, 9, 6, 20, 0]
  - [60, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 6000, 1, 6, 20, 0]
  - [61, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 6100, 7, 6, 20, 0]
  - [62, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 6200, 13, 6, 20, 0]
  - [63, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 6300, 3, 6, 20, 0]
  - [64, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 6400, 8, 6, 20, 0]
  - [65, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 6500, 8, 6, 20, 0]
  - [66, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 6600, 11, 6, 20, 0]
  - [67, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 6700, 10, 6, 20, 0]
  - [68, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 6800, 7, 6, 20, 0]
  - [69, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 6900, 9, 6, 20, 0]
  - [70, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 7000, 7, 6, 20, 0]
  - [71, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 7100, 7, 6, 20, 0]
  - [72, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 7200, 7, 6, 20, 0]
  - [73, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 7300, 10, 6, 20, 0]
  - [74, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 7400, 8, 6, 20, 0]
  - [75, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 7500, 11, 6, 20, 0]
  - [76, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 7600, 6, 6, 20, 0]
  - [77, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 7700, 6, 6, 20, 0]
  - [78, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 7800, 7, 6, 20, 0]
  - [79, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 7900, 8, 6, 20, 0]
  - [80, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 8000, 7, 6, 20, 0]
  - [81, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 8100, 11, 6, 20, 0]
  - [82, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 8200, 9, 6, 20, 0]
  - [83, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 8300, 8, 6, 20, 0]
  - [84, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 8400, 9, 6, 20, 0]
  - [85, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 8500, 8, 6, 20, 0]
  - [86, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 8600, 4, 6, 20, 0]
  - [87, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 8700, 9, 6, 20, 0]
  - [88, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 8800, 9, 6, 20, 0]
  - [89, 0.11226952566826745, 0.002245390513365349, 0.015717733593557437, 0, 8900, 3, 6, 20, 0]
  - [90, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 9000, 5, 6, 20, 0]
  - [91, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 9100, 6, 6, 20, 0]
  - [92, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 9200, 7, 6, 20, 0]
  - [93, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 9300, 3, 6, 20, 0]
  - [94, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 9400, 1, 6, 20, 0]
  - [95, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 9500, 2, 6, 20, 0]
  - [96, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 9600, 5, 6, 20, 0]
  - [97, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 9700, 5, 6, 20, 0]
  - [98, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 9800, 7, 6, 20, 0]
  - [99, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 9900, 11, 6, 20, 0]
# checksum fnv1a64 9e6aea7740838235
