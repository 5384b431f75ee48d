taugait_checkpoint: 1
generation: 31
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

rng: 5891122656647590653 14793821983331372817 16929352457734646849 16452500395242446625 10481046186298977597 9398395812547820946 3347014090052569268 7935921833614970416 6481148111549617661 8153342284796965051 11018954301783279387 4985247701728449804 6195627115721817182 7847767774011700597 4896314186984467235 14522659991848457628 11130332252813543114 16512339894907144692 1485467071740756650 11665189801692030546 7865864109058949104 1996338288784964430 10581581651232477476 10507005011040262383 4891304539481207452 1902396398671123749 13064113865914171767 16525493312856733279 8190873391020352736 10813301410373335386 5482504300328042775 10758442711968804493 16337627050473035972 5925272140154335604 13418091175709427329 14099900331270592668 5147126270237285996 7953686594174238536 6830945391858083712 6432806190228739023 15036549482658906425 17285133890976331891 2992435959648548615 1413559382190866634 12516923286868954025 16126538975369544075 13136689083428154519 4203778408230895649 1519100743638888890 13865103952618612613 4175122531754111295 3501529295278618494 1473385331693198457 5892060476660544384 8467117739605648148 1182379638187982005 5647403590401152154 10587945289430754603 706202009297894442 3788515738998104373 4943917693196771897 1218208437254829626 17406943819907550213 9972181166970739801 7181360739314669054 9490968958875256406 13624240126567091652 15751777856081694672 2730314935162517514 5561577298990346358 9041777718052332231 11354343781571233166 3182025954138650633 17192972201594748955 13643351040788203364 4305889053211301621 6740829594260913884 2673061734779346252 10416511060212519476 4657709916457319934 14151060696972714784 1434630395046739805 2509290628619195416 2638307067727404472 11112633934086624733 1796290642116837108 1139732583097902725 2898896974907734134 1340672132557154975 4530815419171943359 11490152460272128698 11317792516734846469 13317137565977530026 13345656728807990174 7903709770199547656 16941483538170207391 117419757483101238 16180355630097516229 940339523048840948 15368164277895717913 1530674469197907599 13526236914732467056 9501761024121420565 7777997153746727920 8082812713344801931 8918814598183096796 4849421469764340266 254187216482366816 15195430059250629391 11229470073917337295 8415683048569096431 2882199286459325479 5375408915353529652 6193065007797226723 16062092555591139084 3442095672140421465 3204506579735412071 16165304708936932384 10573956178895819671 13860385082183312573 7518882226227145161 3754509439515188271 10400212704978916849 11169006180344519623 17918109096006373530 9918377224408125017 12230366152182136417 8159501279209883107 9099795710481287185 12066744935429085639 3948391645046027629 5449562075209920582 752824744021081072 6110555413609624584 17397494693262635879 16275495585219726749 17021272170586036618 11325516273581181320 10056038542144669614 11039758676275517756 1683727181314409689 5220968383091239460 16614143995427787226 11034980904499505745 11630083000815507563 15551426472162959224 8899755677696566904 8133633202148378228 9779335928927154993 10332372893002918220 17364783100393939412 6712370262961236156 5798222932716794141 1207311234857246977 7971988159988717741 4211143731076716523 4129467153762821366 18202824128700448433 9457259760335951591 16982206774031366319 15024231814250478395 15035255930954641266 4673562305922997104 16378850731683895515 9144129078486500589 6165586243419411293 17752140174496055100 9605175392448608938 17783212368074403162 5206475286945051038 8926323748016942766 1040218853838156623 13561589958825343959 5106171780863511618 699430651913181901 2450652116789715800 10867906513988461917 9973428928514478370 5020132567279734510 15672772766440776441 15773813804222611963 5250480665595866108 1651432712784474517 2651092175464804184 14180047445987430211 15727405416924185910 16901981852751294415 2237614346025134742 8319395835757362241 3654593853283181236 1063009135724070286 4501225617645331413 6168734797671394080 5497961913241987634 1641191631131980383 3450141021122331733 13077398986235423138 12782437139515184822 14156956823089586536 4936746641097622325 12065383812890845936 16876330846386859727 16420416347915052542 2350352844438023332 10930512844492720739 7700132470245862827 4493776220574973005 7868003936718045048 1968346113896974025 8687087915716672261 10308067481003542543 3184899863381391874 16080563655131014373 5190891873136419112 10936978591445290576 10920552393639514378 13926599465933519652 2167601453777387145 16126202621435292618 10434749129727732787 14006213217029079348 10434213652109148183 6002557921573264990 4622007750052212328 3026045528219008905 3427160172743579389 15292928155254165235 13430331839831311067 12614633882732037813 5264479930500495464 3875222212696863498 863087923298646459 4436367801902563426 16628282322416206803 14417020471094213074 10100100498448469432 4138729643226724674 17723232545492622151 5525513872407356590 9825080448429972608 2083133600472841231 2736224536054222806 13826444525122910161 1745154759075229798 8078225185373672803 7567971702910948906 12531863111720163967 6827306230720068784 16079218170227121739 265247698203632310 6024222660972299995 15458626771669955934 10707331631736553858 11045486709142742407 4503539225823308028 5982678976530486668 5833427641439896349 18391865492810794226 8168162378135982948 12629066811194494486 9083782892904739142 6386332467055801471 17668205691007403072 1550139850455805784 16852787462961238347 17764940023966652371 12602374244765542473 16782456885674983877 1460851305770407603 10461880061940940484 7109956950346318488 9556403850737851554 12944354625194536180 9193487839349047802 11501728352307108732 2775158689324202334 6198215200851409332 18178060791793756543 17602603820013544148 7480058613775132000 6037227369976973199 17951725314827731445 5441263919501185373 18088784652065720662 11763788891197674997 1374767229879620218 6443425060682406738 716861601145989280 6686093319409509447 6535716670113031809 4252961724736820698 8705152899495647443 6525318896297361987 11666650753395060771 15529952772181898878 15532352516806985491 5446599339432680694 8174562262975055284 8986779989043264772 9021359874420296369 371886596146187837 11266726031905575444 935409201474092716 429973243411398413 13692165454470837995 733420854965935246 7694123757017775067 13044748734330700098 5646203605317913327 11064042530092265746 8372560158114450417 12183101315471693692 62
next_genome_id: 3200
next_species_id: 43
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 10, 22], [9, 6, 21], [10, 7, 23], [11, 7, 25]]
  splits: [[1, 7, 11], [4, 6, 9], [4, 7, 10]]
genomes:
  - id: 3100
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7340204649592381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04827641159461149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6159412796079371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6282882814628493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43518693315125656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2171267119651417, enabled: true}
  - id: 3101
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.093128614783179, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3881958247635646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4925380340771389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09428600414252764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1180286399228574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5527090074361002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.630937081577035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1024415499420768, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1824055179267483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7072137927968158, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7006460655155894, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4014181237822605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5694438494004506, enabled: true}
  - id: 3102
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3871508994806658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5971150594840247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3297683571386622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3539310152565716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6159412796079371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19893055504523127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2611709308158269, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6321031886633821, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.009092875705876097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.220903169522495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.657032852310629, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7072137927968158, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.105826488629802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6715044888632886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3557375337160239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7637887160150236, enabled: true}
  - id: 3103
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5412823710874529, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04006324037775075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38742826501547056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10120352151288192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19893055504523127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02188790678936381, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3470105807382008, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9660681300610949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5284119902556106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4672811639227101, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.215528426303723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9445730261137772, enabled: true}
  - id: 3104
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6639366453106026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7340204649592381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5944802538136678, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2595925997388642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6159412796079371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.205878912535708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15374115637220076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2431834009315575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4784597037444272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7250756954342599, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010878310200717944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43518693315125656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2200487677925786, enabled: true}
  - id: 3105
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9531363987646253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7340204649592381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27253542254630625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1939848131532975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.02282793711058924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9721671038628896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31107741532452027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6282882814628493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.066925270471202, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0649799436157625, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6824379972035255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8459225651602448, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2171267119651417, enabled: true}
  - id: 3106
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8622094152225104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4531837912547575, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7813725801079405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27253542254630625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.010694801956484978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.205878912535708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19893055504523127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2431834009315575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.028367004215479552, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3470105807382008, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2289459840052208, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5284119902556106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6715044888632886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43518693315125656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2200487677925786, enabled: true}
  - id: 3107
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6639366453106026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8655142371461828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5944802538136678, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.641955283784235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48788527114783126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4535444632006009, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4488296288094928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.205878912535708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5654880002579736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2431834009315575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.141800774024243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4784597037444272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.901017425964094, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010878310200717944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43518693315125656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2200487677925786, enabled: true}
  - id: 3108
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20978145680478932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7076450795648905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4925380340771389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27253542254630625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.945424729457705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12075288935561007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0393955216414954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.610694581877265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43456300983530527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6321031886633821, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4006356765396118, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0649799436157625, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.019705001827409, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7726203505729421, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6715044888632886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8453759510612635, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7637887160150236, enabled: true}
  - id: 3109
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7719714418607496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5971150594840247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5944802538136678, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27253542254630625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4535444632006009, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6159412796079371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6285836135219176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19893055504523127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43456300983530527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6321031886633821, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4006356765396118, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27444327246106065, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8104181804771411, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.019705001827409, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010878310200717944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14222038584347663, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7637887160150236, enabled: true}
  - id: 3110
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7238934383422033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18682668179648093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.714524131292499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6159412796079371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11967278357847577, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6282882814628493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28184704976881597, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6251303927366216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25780005849731613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6715044888632886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4014181237822605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9588468235008341, enabled: true}
  - id: 3111
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9531363987646253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5971150594840247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.691923327791174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27253542254630625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12075288935561007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20691416811791993, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43456300983530527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6676281483586721, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8373784892502109, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8453759510612635, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7637887160150236, enabled: true}
  - id: 3112
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.514926356279956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5971150594840247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2858021418397151, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27253542254630625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1939848131532975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12075288935561007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6300711578089562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19893055504523127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43456300983530527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6321031886633821, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3819990237642707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0649799436157625, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8279017964398939, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7072137927968158, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7546971845126216, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6715044888632886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8453759510612635, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8735316970440459, enabled: true}
  - id: 3113
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.260926337719609, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16990224281556265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04827641159461149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6159412796079371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6282882814628493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22578612528232228, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8748299879895445, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2171267119651417, enabled: true}
  - id: 3114
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7340204649592381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04006324037775075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8189691607481124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5417110879492542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7562855136420643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4813309128949905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.507666660694155, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5262647900610729, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9176507773940976, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4014181237822605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2526441315356405, enabled: true}
  - id: 3115
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6939412625976402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.636153753183237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23733911294241003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.719344347650779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0157837982184919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7562855136420643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.437371675399202, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21775954265249525, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9660681300610949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7023457056570153, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1567157028700069, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8053213509413013, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5705243763457597, enabled: true}
  - id: 3116
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6639366453106026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7340204649592381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5944802538136678, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10767675547746236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1180286399228574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6159412796079371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29509729971744225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2431834009315575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7326234552300165, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.25134568005531294, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.407892840036813, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8096007253261948, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24075568674536263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7006460655155894, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4014181237822605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3524362160465886, enabled: true}
  - id: 3117
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9531363987646253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2607992632494247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4925380340771389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27253542254630625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1180286399228574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15712562153199838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2466526753928378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19893055504523127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.119888765332187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6321031886633821, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24732237052737183, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3532358823555105, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0649799436157625, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.019705001827409, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11986503954731886, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6715044888632886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8453759510612635, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.77908156848203, enabled: true}
  - id: 3118
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4822780917046199, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4925380340771389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27253542254630625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7066815102088821, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38742826501547056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0157837982184919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2202431388810444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43456300983530527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1824055179267483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9660681300610949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7072137927968158, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4014181237822605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9445730261137772, enabled: true}
  - id: 3119
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29986124487576643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4925380340771389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04986652778395004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5047531151896558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12075288935561007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9122495936752111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4114875333812783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7734743127807205, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5866186453803683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0649799436157625, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32991055077673515, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15701178655652626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6715044888632886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8453759510612635, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7637887160150236, enabled: true}
  - id: 3120
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4013585675609888, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7340204649592381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9270515721007493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5611464301876635, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12075288935561007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2466526753928378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19893055504523127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6282882814628493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4006356765396118, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.019705001827409, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6715044888632886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43518693315125656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.68581352072984, enabled: true}
  - id: 3121
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9204398287343203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09851861966874265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16351471787695004, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8771972935615688, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27253542254630625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2182385801720701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3055130010343956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19893055504523127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7562855136420643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4797594586693439, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3234176330706213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6039951563532363, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.007228849128008141, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7072137927968158, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.043612664943611, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8053213509413013, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.870669313306125, enabled: true}
  - id: 3122
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.823268049121819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.636153753183237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27253542254630625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1180286399228574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38742826501547056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48329894913982346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43456300983530527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3072715102909402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8219184314256873, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0493342506533336, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09584136515925035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8053213509413013, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5704954121586352, enabled: true}
  - id: 3123
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7848769638360193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7340204649592381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04827641159461149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4535444632006009, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6159412796079371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16436934351790675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6282882814628493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.025947965794921, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06461324819046484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8402865331723179, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32077247419980975, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7410235294777239, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43518693315125656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3495399774034575, enabled: true}
  - id: 3124
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6639366453106026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5850594096756796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.057601459946599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4985341116006294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27253542254630625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1774887439631176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6528605940174256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19893055504523127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2431834009315575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3470105807382008, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6039484528403594, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.94515553348344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6715044888632886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8579672289368749, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2200487677925786, enabled: true}
  - id: 3125
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9531363987646253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5971150594840247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4925380340771389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8427635676748566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27253542254630625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1939848131532975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4799886327710852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2466526753928378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19893055504523127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43456300983530527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6321031886633821, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2591375581735893, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0649799436157625, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.019705001827409, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6233062570956778, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6715044888632886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2517779902681214, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7637887160150236, enabled: true}
  - id: 3126
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7238934383422033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4531837912547575, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27253542254630625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9800765825738476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.002204425855898834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4051478614335955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8622206153217719, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8661560846077514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25780005849731613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1755374648454695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6715044888632886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4014181237822605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9588468235008341, enabled: true}
  - id: 3127
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.137423636872663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7340204649592381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.903731422069992, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7590910906237824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8141007301731338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.879184173673754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6282882814628493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.40286326627669106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43518693315125656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2171267119651417, enabled: true}
  - id: 3128
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2718448188373994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1130926923493702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6903250630708984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27253542254630625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1180286399228574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5656842115747207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35514700140533817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19893055504523127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.698346357870517, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1824055179267483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6346899411862377, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7072137927968158, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7006460655155894, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4014181237822605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5704954121586352, enabled: true}
  - id: 3129
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3054252584465407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7772343263276598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42644667266505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.636153753183237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04827641159461149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9500243454878868, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4648898610811165, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0157837982184919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7562855136420643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6516820188101289, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5928517136864258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7533552364402203, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6091552208480351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9517217131437955, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2171267119651417, enabled: true}
  - id: 3130
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2718448188373994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1420172422485078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7332222108541004, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27253542254630625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7079204236118442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1909372573835597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19893055504523127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24546948899979537, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6244088068737661, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5027070508082618, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1824055179267483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21416810987478146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7006460655155894, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4014181237822605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5704954121586352, enabled: true}
  - id: 3131
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.190060452119355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8868246006402852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08951957405060018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.73636665641546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4105508551253674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4332559492145974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3366622378498665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47398515188739754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9112947772613669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32007316242915806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3132
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5964563791125235, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9695969282334069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4175694504739218, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6620561127641932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8877686612555702, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20607035508094984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.811535397204572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3066533100194295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.23372979775162572, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2731175024478962, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6855907266290329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9644855612801791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12691079411555561, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7594674985832781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.223592217309782, enabled: true}
  - id: 3133
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.406980599422464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.116323677889756, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0232324656348757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1383635806779613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8540985888570685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5591830839480593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.73636665641546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6135376169414737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0349461027785125, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03518353115634176, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4230104613480954, enabled: false}
      - {innovation: 12, source: 2, target: 7, weight: 0.4138124938862669, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.029372893259649, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9644855612801791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8611233194714967, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5802052679426724, enabled: true}
  - id: 3134
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.406980599422464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9794122201184003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6809540151847377, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.067540983073818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5591830839480593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6576848025350932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9567436627389742, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03475287974155572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5077828495557577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03518353115634176, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.85783675163482, enabled: false}
      - {innovation: 12, source: 2, target: 7, weight: 1.1090371238150873, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.734770175048938, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.029372893259649, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4601896575612281, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18601369376080096, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19599082218867458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.944614193401336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7312578335096223, enabled: true}
  - id: 3135
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2595002509062305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.037623161015816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6809540151847377, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.827331802170435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0169611300332155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7380974884508131, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6620561127641932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.007659053104989905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41753682875554493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3021764217587677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22511421354038633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6855907266290329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5345797231689706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18601369376080096, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7771084380167119, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5582337069675842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33836946552045855, enabled: true}
  - id: 3136
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5964563791125235, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6809540151847377, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06653884098152774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.898179333383853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6620561127641932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.507835182736659, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1977340548967819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20607035508094984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.811535397204572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.173001215202934, enabled: false}
      - {innovation: 12, source: 2, target: 7, weight: -0.19176658527240295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2169085690622468, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7891023967396198, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9868337023070771, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32006750064754846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12691079411555561, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7594674985832781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15633879561612624, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.7531918670993375, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 1.3351497643824204, enabled: true}
  - id: 3137
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5964563791125235, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.243933019993961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8868246006402852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45640218550684897, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.73636665641546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1977340548967819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20607035508094984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4177000509049878, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4230104613480954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02014869405959807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2169085690622468, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6855907266290329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9644855612801791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5176049157455531, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7594674985832781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6542516183274243, enabled: true}
  - id: 3138
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641959035501293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.248579837218177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6949346295828271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0636962219136827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.584387650312186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8067325199878207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5761234230577348, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3844661418091935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4780327701389295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0661850979732979, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3021764217587677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2649086011959514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4242950038091544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7752931248450246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.057313323577020236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.270549294472537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6889254170230087, enabled: true}
  - id: 3139
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.190060452119355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.858334354591969, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8868246006402852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6876294615406047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8826229281815621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1333001995381506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4105508551253674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13629349694063758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1391387527461083, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8046305346127645, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3366622378498665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47398515188739754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0296072049997702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0967895818372442, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7116355652391584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09541930350555095, enabled: true}
  - id: 3140
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.695887384783392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6809540151847377, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2298468215632028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33442533188576706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1333001995381506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9030457045226497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13629349694063758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41753682875554493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43192137856105794, enabled: false}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2937692827164413, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6981055994567003, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.67356784368592, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4862033977378442, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8461790594695604, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3007087897151389, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.4008326957501991, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 1.3351497643824204, enabled: true}
  - id: 3141
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5199142734603845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.855640415872039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.349032996390921, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8540985888570685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36150861227202913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6576848025350932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9567436627389742, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9384511386516698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1519633875962596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7506189925407367, enabled: false}
      - {innovation: 12, source: 2, target: 7, weight: 0.7205852000419741, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7891023967396198, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18601369376080096, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39611772891718755, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4063943023637044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23294842954939282, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.7531918670993375, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 1.3351497643824204, enabled: true}
  - id: 3142
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.406980599422464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.037623161015816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0232324656348757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8868246006402852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.094862264067361, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7649653067936517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.73636665641546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3031881148315942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5077828495557577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03518353115634176, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1444455387978418, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3278220037731734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.734770175048938, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.029372893259649, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9644855612801791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6978006545549814, enabled: true}
  - id: 3143
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.190060452119355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.267226142816925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0463715769027577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.943119190305493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08951957405060018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.538760831556788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23005742290999726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.039227920856237, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3366622378498665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47398515188739754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9414083166206971, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9112947772613669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20430921942768565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3144
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.406980599422464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.037623161015816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.327524806265046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1388360817969871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.700553781007118, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4783938935867471, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6138424217181067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5164412702074943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.01752468161241527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5216073679181188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.901052435126888, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4694900058434208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8511740161142152, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.538852618992148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.636442729038008, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7059265422470573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5600071892187117, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7594674985832781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33836946552045855, enabled: true}
  - id: 3145
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7308148860726261, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.037623161015816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1388360817969871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.700553781007118, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9816114203474009, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.334754338885215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1817837555180248, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.01752468161241527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5216073679181188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46125789643289616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4694900058434208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.538852618992148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.717051445169562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16562386489634107, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7594674985832781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33836946552045855, enabled: true}
  - id: 3146
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5964563791125235, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2192508472103154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8868246006402852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.582188812468944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.103461466775606, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1977340548967819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.017091947365712373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.811535397204572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3066533100194295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.029119761943882855, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2169085690622468, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6855907266290329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32007316242915806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19570972548201016, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7594674985832781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3147
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.190060452119355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.560156876013518, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3781553291227167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1549812610027339, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3445635138921483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6049186617888825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4818095556846291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5216073679181188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0717518956102272, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8934370281789208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9112947772613669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5600311744002595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4350392700218664, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.11891959842506827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3148
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2595002509062305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6809540151847377, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0463715769027577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8540985888570685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.029817098589308796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3445635138921483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4332559492145974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41753682875554493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7966104244959595, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2840139339148312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7891023967396198, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5600311744002595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7532127581787275, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9633232032806227, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8199476312200353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5049274062016059, enabled: true}
  - id: 3149
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641959035501293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.248579837218177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.858334354591969, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8353783589130855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6788781834275412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07773623143272135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1333001995381506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6165687667780548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2592452771356635, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8046305346127645, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.752655005138558, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4355665479527955, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0296072049997702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6855907266290329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9247404417591059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7771084380167119, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0893754512126739, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10291809337887992, enabled: true}
  - id: 3150
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.406980599422464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8868246006402852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5591830839480593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9298725932617191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4105508551253674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4332559492145974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5077828495557577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9911046124725291, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4138124938862669, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9112947772613669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5142512010430393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8524205135425493, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3151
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5964563791125235, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9761681605760546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9695969282334069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.858705005632725, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8540985888570685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6576848025350932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9510067150121235, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1977340548967819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6881451735931545, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2428384590989738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7506189925407367, enabled: false}
      - {innovation: 12, source: 2, target: 7, weight: -0.23646425264821716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2169085690622468, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6855907266290329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9644855612801791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8154616983088889, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8199476312200353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.223592217309782, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.7531918670993375, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 1.3351497643824204, enabled: true}
  - id: 3152
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.695887384783392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5660234792887362, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0956334910582024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13629349694063758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30948048146149054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43192137856105794, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.023142319590854804, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1911450895042295, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6855907266290329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9644855612801791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7594674985832781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0968480025304166, enabled: true}
  - id: 3153
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9128708228786391, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.535410433686477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8991729089303964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.07120714338311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35640617311933087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2856283197854266, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9567436627389742, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7609820684891473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1102152549266622, enabled: false}
      - {innovation: 12, source: 2, target: 7, weight: -0.03187985921855832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5384624399815974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5714154854179123, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5600311744002595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1430812832576426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.728029072496114, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8199476312200353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5489472930777383, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.7531918670993375, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 1.3351497643824204, enabled: true}
  - id: 3154
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.065704615357188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.96808472897735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0463715769027577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.943119190305493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08951957405060018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3445635138921483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3807537822705864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5216073679181188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3366622378498665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47398515188739754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.004677351503160843, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.120175771148858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1462584068684869, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3314148859967033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1869100539502888, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3155
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.065704615357188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6396325080264007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0463715769027577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5858322048516267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08951957405060018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9715486517292495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08945699138733576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4332559492145974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5216073679181188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7653593132388159, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.017603259697713, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3625008113395314, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1214093237187037, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5600311744002595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9750871041472706, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.04991787219938432, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3156
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2595002509062305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7885831205857847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1628144328870764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3461284101261553, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.43000875296298485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6576848025350932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8080417645671054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16524301607737102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41753682875554493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7506189925407367, enabled: false}
      - {innovation: 12, source: 2, target: 7, weight: -0.03187985921855832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10106565086872199, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18601369376080096, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26647383917775774, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8199476312200353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7312578335096223, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.7531918670993375, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 1.3351497643824204, enabled: true}
  - id: 3157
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5964563791125235, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9695969282334069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6620561127641932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.573886632542461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1977340548967819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20607035508094984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7619818214514439, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3066533100194295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22511421354038633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2169085690622468, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6855907266290329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9644855612801791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12691079411555561, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3220581554220767, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.223592217309782, enabled: true}
  - id: 3158
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.190060452119355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3917958839952163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9813927526251254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0463715769027577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.07120714338311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08951957405060018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5041592473043974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4105508551253674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18675518852646453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6560286187687825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1102152549266622, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45475234719475577, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.218223149350365, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5714154854179123, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5600311744002595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2597375638349537, enabled: true}
  - id: 3159
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.406980599422464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.462016984903693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7101780887351203, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1388360817969871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.700553781007118, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8067325199878207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.566227067552835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3377341001105874, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.007659053104989905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5822526659597496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30948048146149054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3021764217587677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6730135484080133, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.538852618992148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9633728301033186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7355945115574964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8267686839552775, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1081316051920715, enabled: true}
  - id: 3160
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2673719039566596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.037623161015816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0232324656348757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6993468224811465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4818200104966871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.73636665641546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1977340548967819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5077828495557577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03518353115634176, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4230104613480954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.41414017901927547, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.734770175048938, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.029372893259649, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9644855612801791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0734849656923755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8338732501221415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6542516183274243, enabled: true}
  - id: 3161
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.065704615357188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.848201886779052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.264112517805815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5521475599318282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.943119190305493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08951957405060018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6620561127641932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0434673056123529, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1977340548967819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20607035508094984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17100883658350718, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3066533100194295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47398515188739754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4973135656018315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9112947772613669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05820149520527529, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8042931062333442, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3162
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.065704615357188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2129090957962996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0463715769027577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4330256156665575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9184133550783493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3445635138921483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.007659053104989905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2878283792978743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3021764217587677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9479318531517904, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4242950038091544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9633728301033186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.04991787219938432, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3163
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5964563791125235, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8529850150649265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12523325550883269, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7506699418641806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6620561127641932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.742628932072931, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1977340548967819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5482687115309702, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.811535397204572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3066533100194295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40981237307538926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2169085690622468, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6855907266290329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9644855612801791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12691079411555561, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4746598915320208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0146788780585842, enabled: true}
  - id: 3164
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2595002509062305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8353783589130855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8540985888570685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.43000875296298485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6576848025350932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.007659053104989905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41753682875554493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3021764217587677, enabled: false}
      - {innovation: 12, source: 2, target: 7, weight: -0.03187985921855832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6855907266290329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5345797231689706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7771084380167119, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.014723421890277, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33836946552045855, enabled: true}
  - id: 3165
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641959035501293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8982101765485253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1912852041469977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0169611300332155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1284532267861098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.566227067552835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8423953096766832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1541761792035164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30948048146149054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3021764217587677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4242950038091544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5470524564155972, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.057313323577020236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.684973440750523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1081316051920715, enabled: true}
  - id: 3166
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2595002509062305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8726371269090664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5282502390772414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.73636665641546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4105508551253674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16524301607737102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41753682875554493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7506189925407367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07146908419054428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2515205958129396, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7891023967396198, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5013553852243122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3167
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2006846833936238, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.037623161015816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1388360817969871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8763615024840203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1549812610027339, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.334754338885215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3828631989402258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13629349694063758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7179069497182373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9517564304600832, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.147805073907856, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4694900058434208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9112947772613669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.717051445169562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8922280140727918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7506798390034706, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.368293991547425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33836946552045855, enabled: true}
  - id: 3168
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7835049101385565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.037623161015816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2940966746642624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8353783589130855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40227096169474175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07773623143272135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6620561127641932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4210475067882538, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.007659053104989905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8294856359368878, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8046305346127645, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3021764217587677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4355665479527955, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6529705873313842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6855907266290329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5345797231689706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1344935084553744, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0893754512126739, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6889254170230087, enabled: true}
  - id: 3169
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.406980599422464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.266764313590725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0232324656348757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2503757023778084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38907277791811756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.73636665641546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6049186617888825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1977340548967819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4817355205291611, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3737573767914847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3366622378498665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4138124938862669, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.504733469315652, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9112947772613669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9644855612801791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6542516183274243, enabled: true}
  - id: 3170
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4140350875187466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2504075024587293, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1388360817969871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.700553781007118, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08951957405060018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.334754338885215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4332559492145974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.01752468161241527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15159813136081085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1102152549266622, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47398515188739754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9112947772613669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.717051445169562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.554130463315216, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1138882211312304, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3171
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.057063620307827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.535410433686477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4102117141792694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.07120714338311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5381055336479897, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5041592473043974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1948954198414097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38924674161953204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9307949177360362, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1102152549266622, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07830896268542875, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5714154854179123, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5600311744002595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6007351664413867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2007521044916802, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5489472930777383, enabled: true}
  - id: 3172
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.406980599422464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.037623161015816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0232324656348757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8353783589130855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5591830839480593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.73636665641546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.007659053104989905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7949743474241635, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6417530152581964, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3021764217587677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4138124938862669, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6855907266290329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9644855612801791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7771084380167119, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.528949056832545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43984262578404115, enabled: true}
  - id: 3173
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.190060452119355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7667151089805575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0232324656348757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0146411679794216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5591830839480593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.789300928706663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4332559492145974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5077828495557577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.02793246413672379, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6322530298081563, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4138124938862669, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.734770175048938, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.029372893259649, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32007316242915806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7205958832364372, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6542516183274243, enabled: true}
  - id: 3174
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641959035501293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.484512209800539, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3339577934427171, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8639556394789378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0169611300332155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8826229281815621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1333001995381506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46308193633875316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15491983141698706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30948048146149054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.25647810531472004, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0296072049997702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6981055994567003, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9003657812312518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6889254170230087, enabled: true}
  - id: 3175
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.190060452119355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8868246006402852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4015239442825735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1945692490220589, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.799272134070832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4816387994892102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7526215887248164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3366622378498665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47398515188739754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9112947772613669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6155241216983744, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0254041796178543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3176
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.190060452119355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.540718724321627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0169611300332155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3190032592891561, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1333001995381506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6049186617888825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13629349694063758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7179069497182373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12559586007602397, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43192137856105794, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47398515188739754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5742028403481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32007316242915806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1763813656303266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6889254170230087, enabled: true}
  - id: 3177
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.406980599422464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.037623161015816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4579805185217622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8353783589130855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07773623143272135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.73636665641546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15032815831191432, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5077828495557577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03518353115634176, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4230104613480954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5057997543358013, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.734770175048938, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6855907266290329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5345797231689706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.622689222707219, enabled: true}
  - id: 3178
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.406980599422464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.037623161015816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6844304018312706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8868246006402852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05613180566400855, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.73636665641546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1977340548967819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5077828495557577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03518353115634176, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4230104613480954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0692557083529513, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.092625012319511, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.029372893259649, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9644855612801791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6542516183274243, enabled: true}
  - id: 3179
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7788526137125564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.037623161015816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8353783589130855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0169611300332155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07773623143272135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6620561127641932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.007659053104989905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7949743474241635, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.779671479311127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7620581255371155, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7838411515556569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6855907266290329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5345797231689706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8980805474871063, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0893754512126739, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5686264744482588, enabled: true}
  - id: 3180
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641959035501293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.2445048394342795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.858334354591969, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8890472911331778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.386325637911127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8826229281815621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1333001995381506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9917751636163585, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13629349694063758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8046305346127645, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05298178195663872, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6719523830751903, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0296072049997702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7752931248450246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31318131322153553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7416828169920813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7370275180171861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6889254170230087, enabled: true}
  - id: 3181
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5964563791125235, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586905814571791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0985227879169686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.781028766351638, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5469986704224283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.73636665641546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.861386037979124, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6312621499427236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.811535397204572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8928716367211211, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38540266077501595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9112947772613669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.440210075029662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12691079411555561, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.42316267816319236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.223592217309782, enabled: true}
  - id: 3182
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9610973974668857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.248579837218177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1365503056538246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0636962219136827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6788781834275412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8826229281815621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1333001995381506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9917751636163585, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9641536897979498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5077828495557577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03518353115634176, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3021764217587677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4138124938862669, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.734770175048938, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7752931248450246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6542516183274243, enabled: true}
  - id: 3183
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.065704615357188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9271566556125481, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0463715769027577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0169611300332155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08951957405060018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1555509576718492, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.007659053104989905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30948048146149054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3021764217587677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47398515188739754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9112947772613669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9633728301033186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2141290147828765, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.057313323577020236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.979561418362315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1081316051920715, enabled: true}
  - id: 3184
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.406980599422464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.758618490411892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9946532104748507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0463715769027577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0169611300332155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08951957405060018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3445635138921483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.540805100403741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.007659053104989905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5216073679181188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7967282650697243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47398515188739754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8831164189911171, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6855907266290329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5024972776484044, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9271846109721454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.04991787219938432, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9463432100534994, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3185
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.322260883836991, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6809540151847377, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.923738088748802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8540985888570685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26458626339154534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6576848025350932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6340588369540828, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16524301607737102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7630979499268717, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3366622378498665, enabled: false}
      - {innovation: 12, source: 2, target: 7, weight: 0.47398515188739754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6640063761211659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9112947772613669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8264854127978576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.269571690416025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8381503632509759, enabled: true}
  - id: 3186
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.065704615357188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.535410433686477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6459409853303246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.943119190305493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08951957405060018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3445635138921483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.041665293867359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07411850384575824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5216073679181188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3366622378498665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47398515188739754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.360653207637484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3944803501570187, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5600311744002595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.04991787219938432, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9126466255281747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3187
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.695887384783392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.444807974459482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1388360817969871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8187111650777326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20651003702958648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.334754338885215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9714834717136591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6396094618834316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6311753100331902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43192137856105794, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4694900058434208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8729786464437261, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.538852618992148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.717051445169562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7594674985832781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6889254170230087, enabled: true}
  - id: 3188
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5559808892314455, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6691944362372904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1388360817969871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2111152434537815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6646474637022162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.73636665641546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6049186617888825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13607665042199857, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.01752468161241527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5216073679181188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1102152549266622, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05683268605531727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7740973630642607, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5256956342302175e-05, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.717051445169562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.520647058591336, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3189
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641959035501293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6906463705559895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.96387157383848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0636962219136827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5522205027300453, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4466100511879434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47302289373256845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9567436627389742, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16524301607737102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29233012851833884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6894632387991906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5508886108237099, enabled: false}
      - {innovation: 12, source: 2, target: 7, weight: -0.16644874821382882, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0296072049997702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7891023967396198, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2882890924600523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18601369376080096, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8199476312200353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7312578335096223, enabled: true}
  - id: 3190
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.190060452119355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4114297366926247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8868246006402852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08951957405060018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5930523792896096, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4105508551253674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4332559492145974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27255959856418227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3366622378498665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47398515188739754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3927173548712535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9112947772613669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32007316242915806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1952387406724696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 3191
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17516624971191785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6676624513177964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6073224953437923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04827641159461149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7770167291595709, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6282882814628493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2309796120735286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2739055249836031, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.043223101420651666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5924977511399492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10158449501540928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2517211380908027, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.011867117450016, enabled: true}
  - id: 3192
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.119381325604225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4925380340771389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2016643338838957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5549863957286978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2144564105349818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3827945186327426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48121173595386557, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4923378690485535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6282882814628493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9364810013772162, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09912682487683146, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2309796120735286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2739055249836031, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44048028070271283, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8050374268014246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.226758398824695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0705091618170357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3939193812643085, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3465481627455373, enabled: true}
  - id: 3193
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0081334710011292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.119381325604225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4925380340771389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.46656009913991, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27253542254630625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14252356717611736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.156219939646398, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48121173595386557, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4923378690485535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43456300983530527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1269659948175121, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6214892548700801, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4692836777126465, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1027525281266084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9349054921081377, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6988351205980127, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.180404734368639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6715044888632886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3939193812643085, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3465481627455373, enabled: true}
  - id: 3194
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.156348714297729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.3846710783613405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0169611300332155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.005063725319704004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7631896114508119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.097276769642889, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.718556576728212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.639438010717626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7437045428286124, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1575620246647138, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1821273531412584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3871808850038627, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.433872870901975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7758057218540252, enabled: true}
  - id: 3195
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.156348714297729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8680243772724374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0169611300332155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7631896114508119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.007659053104989905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.639438010717626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6768977735205355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1575620246647138, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.686449264563491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7771084380167119, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.433872870901975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7758057218540252, enabled: true}
  - id: 3196
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.156348714297729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.3846710783613405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0169611300332155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7631896114508119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.021838787772772452, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.639438010717626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7437045428286124, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1575620246647138, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1527466193866811, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7771084380167119, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.433872870901975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5516968479718154, enabled: true}
  - id: 3197
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.156348714297729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.686668490294672, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4633624500035176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7631896114508119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.007659053104989905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4234393186839589, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.639438010717626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7088324576940546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1575620246647138, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4103666790382774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16512404551060333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23071899495108017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4222315371962053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.433872870901975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7758057218540252, enabled: true}
  - id: 3198
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.156348714297729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.3846710783613405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.39393793021226253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0169611300332155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7631896114508119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.007659053104989905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.639438010717626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7437045428286124, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1575620246647138, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6515731996512022, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0233363111369174, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.80289186630095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7758057218540252, enabled: true}
  - id: 3199
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.156348714297729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.3846710783613405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8528037678742475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4695152655467214, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.262922743776838, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7631896114508119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.007659053104989905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1808734238331577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4893972793413339, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1575620246647138, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.759390662236111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0281728820292373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24508386317228337, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.433872870901975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7758057218540252, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 4
    created: 0
    members: [3100, 3102, 3103, 3104, 3105, 3106, 3107, 3113, 3114, 3118, 3122, 3123, 3124, 3126, 3129, 3191, 3192]
    representative:
      id: 3033
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.1211954421745587, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9556982276585189, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.5555708420744274, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.04827641159461149, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0194372194741308, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.260994445032466, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4157061593070963, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.36085609085712445, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6359230791134007, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9575524865833454, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.35714875210973396, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.7043152028319781, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9900252886525933, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.3115568964107265, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4150323371922666, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9275335531402464, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.227016398514476, enabled: true}
  - id: 19
    best_fitness: 9.957726913874827
    last_improved: 29
    created: 19
    members: [3131, 3132, 3133, 3134, 3135, 3136, 3137, 3141, 3142, 3143, 3144, 3145, 3146, 3148, 3151, 3152, 3153, 3154, 3156, 3157, 3160, 3163, 3164, 3166, 3167, 3170, 3172, 3173, 3177, 3178, 3179, 3183, 3184, 3185, 3186, 3189, 3190, 3194, 3195, 3196, 3197, 3199]
    representative:
      id: 3088
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
        - {id: 11, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.2595002509062305, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.412096424866462, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.6203556202307479, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.6284851731102354, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.8540985888570685, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.43000875296298485, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6576848025350932, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1977340548967819, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.09394503196960652, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.3351497643824204, enabled: false}
        - {innovation: 12, source: 2, target: 7, weight: -0.4348200667601646, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.813214651793008, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7891023967396198, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.3766329078389263, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.03058837202899034, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.43354668941895735, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.342858024318235, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7312578335096223, enabled: true}
        - {innovation: 24, source: 1, target: 11, weight: 0.7531918670993375, enabled: true}
        - {innovation: 25, source: 11, target: 7, weight: 1.717069011332737, enabled: true}
  - id: 36
    best_fitness: 1.027665459500292
    last_improved: 30
    created: 30
    members: [3101, 3110, 3111, 3112, 3115, 3120, 3127, 3128]
    representative:
      id: 3023
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.563108408788544, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.9353692162768197, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9111814794535578, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.6073224953437923, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.04827641159461149, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2328469180220643, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.2975818681404094, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.20851159570048602, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9497439872676393, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3890864982723723, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.376047087553771, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.013493698984880176, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6264514868950621, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9142628420679961, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.068118190550382, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9900252886525933, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9361644102090023, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.45040732009106116, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.43518693315125656, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.20354345719191835, enabled: true}
  - id: 38
    best_fitness: 1.1257716334125267e-261
    last_improved: 30
    created: 30
    members: [3138, 3140, 3149, 3155, 3159, 3162, 3165, 3168, 3171, 3174, 3175, 3176, 3182, 3187]
    representative:
      id: 3044
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9128708228786391, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.535410433686477, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.5310919437704422, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7642569657885739, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6391832303910923, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.3445635138921483, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.3408403172112147, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.29742876991434175, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5216073679181188, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9698356979821183, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.348728910591052, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7084309183892303, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2553303269998081, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.6509980649640914, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6889254170230087, enabled: true}
  - id: 39
    best_fitness: 0.14447854978747618
    last_improved: 30
    created: 30
    members: [3139, 3180, 3198]
    representative:
      id: 3079
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.156348714297729, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.3846710783613405, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.778121302834751, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.4124201281615338, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0169611300332155, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.19637866614875155, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.7631896114508119, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8017448325773229, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.007659053104989905, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3560297122035827, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.639438010717626, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.7437045428286124, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.1575620246647138, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.678695969210664, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.45259450120094247, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9324766276036555, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7771084380167119, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.433872870901975, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7758057218540252, enabled: true}
  - id: 40
    best_fitness: 0
    last_improved: 31
    created: 31
    members: [3108, 3109, 3116, 3117, 3119, 3121, 3125, 3130, 3193]
    representative:
      id: 3108
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.20978145680478932, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7076450795648905, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.4925380340771389, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.802970513620439, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.27253542254630625, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.945424729457705, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.12075288935561007, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0393955216414954, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.610694581877265, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.43456300983530527, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6321031886633821, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4006356765396118, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5787375727682733, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0649799436157625, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.019705001827409, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7726203505729421, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.0440546468083447, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6715044888632886, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8453759510612635, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.7637887160150236, enabled: true}
  - id: 41
    best_fitness: 0
    last_improved: 31
    created: 31
    members: [3147, 3150, 3158, 3169, 3188]
    representative:
      id: 3147
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.190060452119355, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.560156876013518, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.1547493334767518, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.3781553291227167, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.5884611860599487, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.1549812610027339, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.3445635138921483, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6049186617888825, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.4818095556846291, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.7387284589907974, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5216073679181188, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.0717518956102272, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8934370281789208, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.9008461927001843, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9112947772613669, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5600311744002595, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.4350392700218664, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.11891959842506827, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
  - id: 42
    best_fitness: 0
    last_improved: 31
    created: 31
    members: [3161, 3181]
    representative:
      id: 3161
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.065704615357188, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.848201886779052, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.264112517805815, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.5521475599318282, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.943119190305493, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.08951957405060018, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6620561127641932, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.0434673056123529, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1977340548967819, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.20607035508094984, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.17100883658350718, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.3066533100194295, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.47398515188739754, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4973135656018315, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9112947772613669, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.05820149520527529, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.5351642464499666, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8042931062333442, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6926494710720341, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.3306451728534085, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 495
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7154724532022283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16842772207783496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9758396148832427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7934105579718683, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8143682691901567, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6906561795117242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33573602144350434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46200827307246034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22388090670642313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5577990835891088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7171292555476915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1537456569883454, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2271358270439935, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8566324555610094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.49006654293808993, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.43560668565919286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9077020431041463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.751475455661905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5782808221459098, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5638762465532483, enabled: true}
history:
  - [0, 4.992155354079784, 0.07072379862667398, 0.5345490270426279, 0, 88, 4, 6, 20, 0]
  - [1, 5.045234774094885, 0.1476648721367901, 0.7426410512721179, 0, 172, 5, 6, 20, 0]
  - [2, 5.045234774094885, 0.17998793721605216, 0.762664757765309, 0, 211, 1, 6, 20, 0]
  - [3, 5.045234774094885, 0.08276831953659414, 0.5303060660129354, 0, 300, 3, 6, 20, 0]
  - [4, 10, 0.196005774595006, 1.1491904084695497, 0, 495, 1, 6, 20, 0]
  - [5, 10, 0.13698647532232164, 1.0220799014707083, 0, 500, 1, 6, 20, 0]
  - [6, 10, 0.1773741933950361, 1.0494995282225568, 0, 600, 2, 6, 20, 0]
  - [7, 10, 0.21222032688648562, 1.1019491413958324, 0, 700, 2, 6, 20, 0]
  - [8, 10, 0.1721995232951038, 1.048822058139897, 0, 800, 5, 6, 20, 0]
  - [9, 10, 0.5894417206142974, 1.8869757185142628, 0, 900, 3, 6, 20, 0]
  - [10, 10, 0.266349274812368, 1.1303082088614003, 0, 1000, 5, 6, 20, 0]
  - [11, 10, 0.3495746194811031, 1.3408221792880632, 0, 1100, 4, 6, 20, 0]
  - [12, 10, 0.4011335464830376, 1.5741647635164877, 0, 1219, 4, 6, 20, 0]
  - [13, 10, 0.4722044429043061, 1.3880642387291386, 0, 1300, 3, 6, 20, 0]
  - [14, 10, 0.5507076809915654, 1.5655447801914397, 0, 1449, 3, 6, 20, 0]
  - [15, 10, 0.7030048548807883, 1.9605596518907198, 0, 1500, 4, 6, 20, 0]
  - [16, 10, 0.5347070202436559, 1.319495378777508, 0, 1600, 4, 6, 20, 0]
  - [17, 10, 0.40336669138885717, 1.3817270425863721, 0, 1700, 5, 6, 20, 0]
  - [18, 10, 0.7171597255569911, 1.9995282514817072, 0, 1815, 3, 6, 20.01, 0.01]
  - [19, 10, 0.5315048123346523, 1.8546347868104824, 0, 1900, 4, 6, 20, 0]
  - [20, 10, 0.35706505208210104, 1.5830412077020743, 0, 2000, 3, 6, 20, 0]
  - [21, 10, 0.38090297028329145, 1.3875038984554875, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 0.36594880314763595, 1.3313138550213512, 0, 2200, 7, 6, 20, 0]
  - [23, 10, 0.6536502149767799, 1.880001671091117, 0, 2300, 5, 6, 20, 0]
  - [24, 10, 0.42534028141564073, 1.4633249761537788, 0, 2400, 5, 6, 20, 0]
  - [25, 10, 0.399970528331304, 1.3741168724464234, 0, 2500, 7, 6, 20, 0]
  - [26, 10, 0.5775801708856114, 1.7077573431146624, 0, 2600, 10, 6, 20, 0]
  - [27, 10, 0.8328675943661744, 2.1789276629034955, 0, 2743, 5, 6, 20.01, 0.01]
  - [28, 10, 0.5893472553473069, 1.9723182461041715, 0, 2800, 4, 6, 20.01, 0.01]
  - [29, 10, 0.65921232618335, 2.0300662345568536, 0, 2900, 3, 6, 20.06, 0.07]
  - [30, 10, 1.0958623306098247, 2.368671181481958, 0, 3000, 6, 6, 20.2, 0.13]
# checksum fnv1a64 fe8510d89097d59f
