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

rng: 17553615353404806390 6117024396931901574 11134937592938213446 6194864569391609559 1488204448680538590 564146116171736363 12803914409689191357 6330855151663033581 2385843177751149245 4745019670778626976 9669212330021236781 7007815579759691440 564007893304229923 17932152625887088179 3285421957050727610 876105209282493843 17292054159299442526 4565534771083491782 15670780251342735832 15788867045369316115 8541400551214413940 7211184959944124829 9059409429995019139 8213788271996748471 5458039872468622006 9701762847061882229 6553536638770922028 11821787296222320897 3741440986964699156 13845673302977316718 6728009255123734681 13909014613969657452 17822853599269770464 4586048208029426937 14131445619639287834 9046504285679627916 6642659066353123573 14923700212532259698 14070347516505412164 17541920883292999864 11084460483394190654 7517178172572890144 6868787919930003346 7701962062909761865 9646726579598268677 13163901024482729092 5702843448387958076 11735935559430351878 11453810741228973627 261828695841584714 10205100372393690015 7865689836862203564 15387461359049261268 4423889016776689892 7297598120381174269 11477458275292275129 10510493263789691180 3477442530431978394 12294732070000972624 15139251828480661683 8871390010042602145 17840643778022077999 15495848507785227303 6071193902031238634 9543196636344731712 13687276205727067468 8463879233149448740 16222792158626751042 186500365945716481 2519936041986660981 2628675412986756999 13001894223008751620 16868902455971710096 18282560400577784520 16447439667592107556 12620640226543370137 2901054310788829157 18269350425815170447 10703494328522960853 11991714950724486889 17634228719722741182 5462529920573811029 3847214255421120357 12759606930715765793 16011585721154498291 10238240102839166688 8034572412960369227 15708363516850750892 8828372395044827345 10388877424943297183 4530853424014741579 3684798533252841127 7730414112183319066 10846022364626571518 15701305773351685378 18164271885812325988 9133294464434166428 15064737831870330847 1998623750493884125 12899571914870347834 6517668082943946521 5587202586950483936 13026810520117918151 15755437672324503004 12201062866477349367 7191254253659741862 11594526192410065952 7768356996437425328 14642934308695701740 4893326214326854059 18365067366140016315 11208566801298175912 10673149941843734630 280547788409646430 9145615799426908334 2783822708648483085 2505803000875119920 6063828042380841014 5480210506721774872 4668184496135166202 3590851669196245190 9946885555724296093 14648220463723981125 9398173207166886810 9574565315320840070 18237674522329540529 2354153290838792428 7945335166999694899 15713210696512732422 17643012456262093684 7250179457112404412 4355920208574261693 15843048379322239537 10810981944718736047 14990113604722134040 17281021894804113172 6286166357149533289 6794490279942330849 12426389713665174993 7507681662058728893 6277472867823016791 4375594828559067290 3689263108189445579 13946697381652440161 7638198422627238167 12498624486091082226 15390365515420197305 11605761062628208649 3074596727313270291 14331210629538313527 17118879447426419636 5693053418371514225 4849010241067417030 15966165435887326545 17099595378977546364 5294312675001096114 3010617857995219841 5599105879693440501 12624189747290380413 3066314173992490261 4184949626217283337 5481094283568324086 16730698391690745009 13272405591797166395 11679950748336636329 17939858795049256140 3503105108256480978 14924573475467857762 3316094019087266692 7387439026136809487 6127427649750690515 14572867321419344166 1780733957043978318 18087800523573755307 6343312674098759338 2533569181396989965 13496420788284134514 12224221652655158109 3098929677255479783 18253311232766757292 3107112182992149680 14547096685931826517 14032439689037317220 9180538700269457381 8733666393974686638 16757216294448043901 5608431038800329325 12601696099489370889 1137626356802488751 18144220864762797775 13570693905232299463 17471335649866548748 13036725267161272942 9337859821815684857 14340517296233884866 2610348023049621100 3711769207769875517 2291246190881997611 11392215977192761983 14782832508623602681 14897681660643022196 7482823559464596112 17040268745963134607 3461323970888668020 4263640535011981477 10292429054643455207 10017740323976618917 5111461026172837971 18108397554471545826 9791661023304160541 17834067906676371664 18204996939841022072 14969348617230403716 4809646414964467125 3325672947466757912 9323967072103980704 3045017906714338987 17256220899335496992 9257191382119889704 10785881814327633111 2805695298420259199 17477974903913685469 10076077435914564427 11980275216495405353 9135613088633573910 17172786275087210072 11026345787950848632 309798797669254851 2869588037754370369 17733640054210053450 1003074851511274459 8139762262537128055 15554411576769638596 4178445901078024870 4146159157481006233 14617220746091873617 10609682434575194119 18155695437268632280 1438316263935067212 13162464536366175116 8693902507594405973 17592115522584357610 11361741200860458445 14956202001692946018 2675040187199295083 17743750822336471212 8719060378631500237 16753914122222695781 10277526398823141127 13909245755547888774 10375209796426398535 6071278045744797870 17537905774370376960 10568347996598411226 14341711390768595625 7831056961375610900 5735327885234269000 3262111322289762298 10993472689373260156 78498283874731736 3130213708981032428 5770824159660574672 8286203550111582866 9325390597401115846 4086255305207149831 2100267234557646484 8174794582807302324 3333386445309167864 10615937362427542641 5581863713434618628 783534544896634241 4291437355549731444 4335024678321661036 120471162240442733 10062219880088276306 17288546756773585738 17226035364296933034 7444253264669044347 8430038883831368775 17869583705344539519 861157141515141562 4262224093806750521 1982776134484072555 16266398659242920242 15935114076640696217 14432950609383544343 8279907681256620437 6673047411570328505 1733188448895143929 5023605069779706469 4049588353714997869 16009186938459705598 15033127117864777970 8592550119071322533 15747269846119493334 12721532092627056814 482914460115689993 13502484423797588985 14226827239042165006 7713822526152343767 18430159976846952941 12739438485750129693 4868038170432517829 6073788167962369309 10747491870826757465 15923102876600795795 9490692415453025656 486261714305328016 14964667239055250888 17157494416150094818 3629219864049525194 6152929807845653961 194
next_genome_id: 10100
next_species_id: 208
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 9, 20], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [9, 7, 21], [10, 6, 23], [11, 5, 25]]
  splits: [[0, 7, 9], [3, 5, 11], [4, 6, 10]]
genomes:
  - id: 10000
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4360303938260477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3898393259027805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100089383152849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6092330044119395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07800604677553813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.267725154933235, enabled: true}
  - id: 10001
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9468673188128904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4705181378216011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13470089451734135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16266100370616352, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8141428563179545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3963138569932001, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.022535426060369235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6813925278426904, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35798910864331096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4945489893055568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.02461934303122812, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31749953931033603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4174243515996867, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31222417825438975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1099627667268694, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4280065628305434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5047232587989137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8057763239963869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3701234283318783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20355249266082445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06604167530503152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8823779939502596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4519145653492237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4019522054154725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2586341687627265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.04066773443377104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9446172737866513, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5682778976552867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7991616063643704, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1441187493139022, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6360108683051905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8461041456076988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2940894474835178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31689209424642206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22675447106079055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8823779939502596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4519145653492237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4276692606678587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9554441625295325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.04066773443377104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9446172737866513, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5682778976552867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1441187493139022, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2184201626080104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9244342346674335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9632214563475652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45478677683158397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07284241885910012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8870552531322548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10576351211537893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49136734257825704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.062980890714125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22675447106079055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.14598723179722328, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8014395337630716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9554441625295325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5177651055196609, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0080627911641566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8920808362957817, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6756413597573903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4010908439103806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10305189147870039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2603223311491224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4573881610304006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1446379564278055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7554982685741427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11291421450072747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.050675746470629945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8325331606931465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23243880923853633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791416049709165, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8728349817518074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6203049219005288, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2660706574677205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05535126703865048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.887383642965327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9106992756130804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4461047091580007, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11291421450072747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6676339904096942, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0813247795154228, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1171545764937016, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1435456092425702, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04890440201167855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4103014252860213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7746630510865653, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1441832130354834, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.373189837961292, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3898393259027805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.01675724738521084, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6047298942473123, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23243880923853633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07800604677553813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.267725154933235, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8916539672259343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.012861106581593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10576351211537893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5034088941521233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3175669202814917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28753093924415685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6092330044119395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9363424477172042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8687882332648387, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2765225996255338, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0742947963559772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1337473430445561, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.267725154933235, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2184201626080104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.671314950718745, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7561304539687909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19812417023109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1100099157037977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0170398070505313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9410664803640618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37848345228565194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2120665493091323, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5198123763696523, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6392579230707202, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8949148035393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9981924063668048, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5093722126989353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.7342092059326575, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6416279232270486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14262990633801753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4010908439103806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10305189147870039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2603223311491224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4573881610304006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1441832130354834, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23296989190969786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.032048431725069, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11291421450072747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.050675746470629945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1393372298907188, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15509433870879435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9981924063668048, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.492659048452575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6203049219005288, enabled: true}
  - id: 10011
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8604987919764541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9168154637994921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4306893172049586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0053427599827862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28754507397568263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.558288910425165, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04613404861365489, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.40994318471748636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3344738229948384, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.533917539660603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.552206562640196, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.598149724441645, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.993418520152556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16108219903230553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43455251543818596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08571411366889181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18781397652885745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.903826323905883, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9596187207606511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45331434051359715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1812178403000972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7826216798336916, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.1936717111641975, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3270302191231658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07412143490190337, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7217224483354412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19812417023109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8141428563179545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.29233826032607413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14122436105267644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.812433899220418, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22675447106079055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35798910864331096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4945489893055568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10397843694618847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9554441625295325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4174243515996867, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5177651055196609, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9981924063668048, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0786829324477814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6538992781157797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5633094064575614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04156745630815162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34267037701072534, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4974871474123254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8780678009353313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3194936925631677, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3344738229948384, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35701665014582384, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31749953931033603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6495389227178656, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.993418520152556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6998696953804449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.28295444735421243, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34074112224310926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21507113056541594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10305189147870039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2660706574677205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3312618498274369, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.388899022842468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3274866566286801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7039202574053652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.29982978070125355, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6559613286246888, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11291421450072747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8014395337630716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.739765321690816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45033409961062376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5342859653949212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0871556441770736, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3270302191231658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.01821982357189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7217224483354412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.468746998106066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2925571400051703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8141428563179545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8394748411945393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14122436105267644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0444931296064563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22675447106079055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35798910864331096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4945489893055568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.41571681076842354, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9554441625295325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8949148035393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9981924063668048, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5093722126989353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3232120890250307, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5044189754686582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17500340980705276, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6654169537759764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04890440201167855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0029666655085568983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8141428563179545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.887383642965327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10873854384030335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0494350209753893, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11291421450072747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7381516603747512, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5335733879971145, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0080627911641566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.492659048452575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.078013397624389, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5266949831599759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2660706574677205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6301527525687989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.388899022842468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.005115766573806413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8099067082634162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45331434051359715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02677149869385617, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6676339904096942, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6060835448434223, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9475067575602059, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1435456092425702, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4360303938260477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19972211346354435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2660046594409107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07825330005454789, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41362146552922724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9060733371954848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3898393259027805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7196821910754234, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6092330044119395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9248798719752653, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1404259639313805, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07800604677553813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.267725154933235, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.312919517392901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7182421944582478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3438786823749365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.607452451864201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33694584406812605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6470694347390914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3898393259027805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.027023852239148327, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9488590282141185, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9366134892158298, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7137462934309652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.257382369916843, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.849859992173702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5638759257365635, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3281123276031567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41362146552922724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9596187207606511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3898393259027805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46296185510408383, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5353818572849898, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1404259639313805, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1435456092425702, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1533720853309894, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3270302191231658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.01821982357189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37484908435955405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10044956556900936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8141428563179545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3963138569932001, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7614008759724651, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7436626083898121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.882444156353587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35798910864331096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5964404840219197, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.02461934303122812, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5274767939306542, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4174243515996867, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8949148035393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.362868426891891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 10023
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
      - {innovation: 0, source: 0, target: 5, weight: 0.16108219903230553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6000838839887511, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3979979624992032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.780271845863513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04156745630815162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08571411366889181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6830129756303417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19498782691352068, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2727169564047727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.41852529298986857, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5672947627453355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1812178403000972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35701665014582384, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6495389227178656, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1719067664962168, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.356556870385788, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4360303938260477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5690277580925477, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9484567588880193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05535126703865048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7596044553294803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9596187207606511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45331434051359715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38430233063522323, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3623340513833842, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5572792363109653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9774472963945927, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9042964870023082, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1435456092425702, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.826555720195604, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6258149243012836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4486696901796869, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31931114234190283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0029666655085568983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8531272146973419, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1441832130354834, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1671352992569413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11291421450072747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7381516603747512, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2157169382934, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3957197267516146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23243880923853633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6584534087973735, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.413322385975024, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6203049219005288, enabled: true}
  - id: 10026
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9367320226427038, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14310069224257954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3281123276031567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4573881610304006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41362146552922724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3122336771636829, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4545847134502795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100089383152849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20536300119767717, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1393372298907188, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23243880923853633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07800604677553813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9076941127786858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4280065628305434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8286348975313271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4727991403724806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1732344055789167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6582327282301352, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4061783908392411, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4254837938638636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.261789700733747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11291421450072747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04775172964529317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07426795674504094, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9446172737866513, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5682778976552867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08927148237457927, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6203049219005288, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4280065628305434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.659491298062676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13387966282195385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1636512420043144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5333872361892719, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.887383642965327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.007539541004043582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4519145653492237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7669676770822803, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.079285965506031, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6990695853924045, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9446172737866513, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0080627911641566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0786829324477814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3185364113864178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0608702134450394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.012861106581593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7914513556110738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5630799777605914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10576351211537893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3274866566286801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0601509468974464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28753093924415685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8014395337630716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7116786999406061, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2844016278231453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31222417825438975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.993418520152556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.430442055601753, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0073333298672287, enabled: true}
  - id: 10030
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5044189754686582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6414862748997637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5966227869120713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.887383642965327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8780678009353313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3009688970750345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6989830895746902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2759584265954881, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4945489893055568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6092330044119395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.39124885261459397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6495389227178656, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07800604677553813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.38097805985615835, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.267725154933235, enabled: true}
  - id: 10031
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11726886066842668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.737015160914863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9632214563475652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1545204139064006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6475318976752449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31689209424642206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.470400362460897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0444931296064563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22675447106079055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43108205887202694, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9312256403042324, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.41571681076842354, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0928824622666728, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26989760059664775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8846988261781494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2911404136432578, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.06664843726942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4667345498814695, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12709852547304076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.608484946600097, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2660706574677205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05535126703865048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.388899022842468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1900509832384203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6938177505521581, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45331434051359715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4625244469772157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6760068718836831, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13600760662008005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6675601722017923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11726886066842668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44530652978225405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9632214563475652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4053250120203768, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1676688525811616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.470400362460897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2856516400998728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22675447106079055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35798910864331096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9312256403042324, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.32799318729545107, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.47193725741338294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8846988261781494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2911404136432578, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5093722126989353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3232120890250307, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9698322984407413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4894039188356519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.973491588434547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5770955847616254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12038117796677686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04156745630815162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8141428563179545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9011724443619377, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6470694347390914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48827982085426036, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1613920500086652, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.027023852239148327, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.29040397065531537, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3112273631271235, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03188673038953933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0080627911641566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0686320396084237, enabled: true}
  - id: 10035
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
      - {innovation: 0, source: 0, target: 5, weight: -0.11726886066842668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5983422185539622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3775030964935843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31689209424642206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.470400362460897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0444931296064563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3898393259027805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100089383152849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46268922961123404, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9554441625295325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6605126131345564, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8846988261781494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8389901072138712, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0837971228485666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3232120890250307, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11726886066842668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44530652978225405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3190409350380747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.470400362460897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6834692656890017, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5658396527674374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4519145653492237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5927038334062841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20330310811629038, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.04066773443377104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7738951808167425, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5682778976552867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1441187493139022, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6684581442898507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0184059410258048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5012431241071483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2660706574677205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3140520849796127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41362146552922724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9596187207606511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45331434051359715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.004140243410529987, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8547559628314951, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6092330044119395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9248798719752653, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2572593265423047, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1435456092425702, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1533720853309894, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5044189754686582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.671314950718745, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9632214563475652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19709283309153525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06447404609300555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2453215818548324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.823315596772672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8780678009353313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.469262659826506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7536050934500049, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2759584265954881, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4945489893055568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10397843694618847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1592874321137243, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6495389227178656, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5579368528462918, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5093722126989353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 10039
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4360303938260477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3281123276031567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41362146552922724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6152394098718295, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24865928885062416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100089383152849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35906022485240086, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9248798719752653, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1555616192917581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.656634613321793, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.633343017373048, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1533720853309894, enabled: true}
  - id: 10040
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6998696953804449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34074112224310926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.012861106581593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10305189147870039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20437182847180763, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.500782867966974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6973290834532095, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3898393259027805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3655340081709003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8014395337630716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6471286267284488, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07800604677553813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35791622579364335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.267725154933235, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4360303938260477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3103791855548137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31754802948082844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9414866047267998, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.015366226512934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6385651401408564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1177491531910406, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7765412679448711, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5828486883358044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04474454760435918, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6739796506726649, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8432849193562488, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03188673038953933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4491057773448282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.873562698001213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.267725154933235, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4101027638459545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19683486934163597, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0029666655085568983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2565730663197141, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1441832130354834, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0604773207768516, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5180328618561213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13311949796050232, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11291421450072747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4575128661519028, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31749953931033603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23243880923853633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0185738605931796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.492659048452575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6203049219005288, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4280065628305434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5047232587989137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5066899006173077, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0143459161240731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4363015946744213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6286744264173529, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0785861055061525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4519145653492237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5927038334062841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.079285965506031, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.04066773443377104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22895423920014246, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5682778976552867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.05124063323260408, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7331886707565642, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.057755657740501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4010908439103806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10305189147870039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2603223311491224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05535126703865048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.223250531173524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2645445534852848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45331434051359715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.050675746470629945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9475067575602059, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5552885798367175, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3064487816965984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4215853233133184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.012861106581593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4891430988551585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6795849266022099, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.029456157910366793, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100089383152849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8014395337630716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8679120125565718, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08867922971852688, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07800604677553813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3082948355940514, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9985168949970924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5047232587989137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0143459161240731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41258113644307237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.707306653386666, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8823779939502596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9778757013571217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.41571681076842354, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.079285965506031, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4475617294096069, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8846988261781494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2911404136432578, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5093722126989353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3232120890250307, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8697263686281709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9632214563475652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17514448633535584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7376501900932074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08571411366889181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31689209424642206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19498782691352068, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8046672080030317, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35798910864331096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8270383013065459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34133777894580275, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.28683966066748895, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.739765321690816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.873562698001213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.271575364200451, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5032558883285905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.425799232154664, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2660706574677205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4061783908392411, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1441832130354834, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1446379564278055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45331434051359715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1852882985119909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6676339904096942, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9475067575602059, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1435456092425702, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.492659048452575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9150441136903757, enabled: true}
  - id: 10049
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
      - {innovation: 0, source: 0, target: 5, weight: 0.16108219903230553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4155108593245156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.404950479613065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2962336034467481, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.409966109533852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08571411366889181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.387062709390214, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.022535426060369235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2727169564047727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.432425585774982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11001653636132269, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9085821763557966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05653104255690239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6285532896172743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3833750676733651, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2927057840388776, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.873562698001213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.967214714858322, enabled: true}
  - id: 10050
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4360303938260477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5047232587989137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8386231845682495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0143459161240731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5146721854965892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.57571325889173, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3898393259027805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4519145653492237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5927038334062841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5262528711071637, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8966506717082987, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.267725154933235, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5044189754686582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.038648908924417094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04156745630815162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8141428563179545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.887383642965327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8780678009353313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9538892334406959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5283379751501683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4945489893055568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35701665014582384, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6495389227178656, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0080627911641566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 10052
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0786829324477814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3185364113864178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0608702134450394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2962336034467481, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2453205836286939, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3857657520036944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.022535426060369235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7096366379441699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3344738229948384, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.533917539660603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31749953931033603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.254015774532405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31222417825438975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.993418520152556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6998696953804449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35310576410112793, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2246788777079984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34559418897499533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7998880418711881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.051161372987755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10576351211537893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9142275562788418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.724659831672816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08030866412019286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28753093924415685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8014395337630716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8679120125565718, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.739765321690816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5148820526553604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5342859653949212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.683680657675911, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4017894672806438, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4894039188356519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3532978256241486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.250272090117142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33694584406812605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.015366226512934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6385651401408564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49136734257825704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48827982085426036, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23821383106803268, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1501716952729221, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.027023852239148327, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9554441625295325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5177651055196609, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0080627911641566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5093722126989353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3082948355940514, enabled: true}
  - id: 10055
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0786829324477814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.01821982357189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5375245590574399, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25815541082724647, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2962336034467481, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2732603494760314, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8141428563179545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3963138569932001, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.022535426060369235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7436626083898121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35798910864331096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4945489893055568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36710943452107325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5274767939306542, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3833750676733651, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8949148035393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.993418520152556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0786829324477814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3185364113864178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0608702134450394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2962336034467481, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8141428563179545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.30981606419048385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.386922590536277, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3344738229948384, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.533917539660603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31749953931033603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3833750676733651, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.011018987393903168, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.993418520152556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4360303938260477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0790521789657448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.780271845863513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3337973341226197, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3015846296148855, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41362146552922724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9088859470571942, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3898393259027805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1812178403000972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2894267790846029, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6285532896172743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.739765321690816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1404259639313805, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1533720853309894, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4280065628305434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5047232587989137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4541537437519806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0143459161240731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08607693984844356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1221567873889302, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2751848479581622, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4519145653492237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5927038334062841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.990254263662367, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6564202703345364, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9446172737866513, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.103935841302647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1441187493139022, enabled: true}
  - id: 10059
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4360303938260477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.04442780496407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3281123276031567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.221075885087409, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8588743357786199, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3898393259027805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100089383152849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5261752343107604, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1431316934194395, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1404259639313805, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07800604677553813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1533720853309894, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8678498293528946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6654169537759764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.780271845863513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3337973341226197, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6052586943016289, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4768132158215814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9076206087386776, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1773631960123757, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5672947627453355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1812178403000972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7381516603747512, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.77241501418208, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.739765321690816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0810426079998599, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.7875260367027606, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.492659048452575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.7481407509556406, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6998696953804449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.321333045319603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5047232587989137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13050200162848388, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10305189147870039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8075881713104172, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0143459161240731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31021186621819496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8823779939502596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28753093924415685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5927038334062841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8679120125565718, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.13562243241491068, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9446172737866513, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8739823423141474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4650081910261195, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16108219903230553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5382622544233173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4176159981540962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08571411366889181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19498782691352068, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7436626083898121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4191250853139612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8849265765229253, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1812178403000972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2894267790846029, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5274767939306542, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4174243515996867, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9981924063668048, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6416279232270486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4010908439103806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10305189147870039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16155008677271349, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3762073132497526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15179675982137864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7436626083898121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4545847134502795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6139441558031592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.050675746470629945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1393372298907188, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9702081680762917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23243880923853633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7054432734922562, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8728349817518074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 10064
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.375615139834735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.01821982357189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7819552170563915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40750813268162833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8141428563179545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.887383642965327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14122436105267644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11659659681533929, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33716694968164734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4945489893055568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.27419916913328796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9773655817686415, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4174243515996867, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17097211369325443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9981924063668048, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04615190653398499, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.435959865645081, enabled: true}
  - id: 10065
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4360303938260477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6035374884885067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.134256814860102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.025792896452903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3898393259027805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23523613781764507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6092330044119395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07800604677553813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.267725154933235, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4345144429801241, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4337929482115159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.388899022842468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9596187207606511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7001689677821058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11291421450072747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6676339904096942, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6631948149826086, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9475067575602059, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1435456092425702, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.29451343502989, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2184201626080104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.671314950718745, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9632214563475652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45478677683158397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04702878241233132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18752213582883184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09631457879270894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22675447106079055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19311028503437483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48988568882916006, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10397843694618847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9554441625295325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2453240995084587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0080627911641566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5093722126989353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6654169537759764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04890440201167855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24632904143062506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0029666655085568983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49691960675305735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3898393259027805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100089383152849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7381516603747512, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4232434326716448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2040511568563713, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.038313408668232, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.492659048452575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2996356468043775, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5044189754686582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33923330084225084, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16532725276996862, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5500103624284242, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9562262079538546, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7148109218368836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.022535426060369235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.558288910425165, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8580132534461693, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5406018588376666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7810291136703441, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3833750676733651, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31222417825438975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0080627911641566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3223571376706373, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5044189754686582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34854841239494994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2635237948647459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04156745630815162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3117121980788744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7394542356755028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8780678009353313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2759584265954881, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2923545422161782, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35701665014582384, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.338514864552332, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4931680746753888, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6495389227178656, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0080627911641566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27431324478136326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8091502060146711, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34074112224310926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.250272090117142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10305189147870039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.015366226512934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4088295065763995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9453487693833086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6470694347390914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.724659831672816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08030866412019286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31650439722546575, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.027023852239148327, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.29040397065531537, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8432849193562488, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08867922971852688, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21825387991258305, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3082948355940514, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1514059736978286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08571411366889181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19498782691352068, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4191250853139612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0029325935146465, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1812178403000972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0878397419778554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6285532896172743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.04066773443377104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9446172737866513, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5682778976552867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.7481407509556406, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6416279232270486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6421408052364086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7392456981041884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4010908439103806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10305189147870039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0278254351890634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4573881610304006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6117989144783196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7436626083898121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.049734355058991986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17037888441096957, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1393372298907188, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6024824569157106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8817095104199991, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8728349817518074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01854576849418388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6654169537759764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3708911789613336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11998652564233775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4061783908392411, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4800575021396336, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.29280790227148296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11291421450072747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.533917539660603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31749953931033603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4902428670135142, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.993418520152556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.492659048452575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6203049219005288, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7568995969090222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.038648908924417094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.798258407878271, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9614498969253766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8141428563179545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.887383642965327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.124618900436801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2759584265954881, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7160784797796085, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35701665014582384, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6495389227178656, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0080627911641566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 10076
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
      - {innovation: 0, source: 0, target: 5, weight: -1.0786829324477814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3185364113864178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0608702134450394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.012861106581593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2962336034467481, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6385651401408564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.022535426060369235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.724659831672816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08030866412019286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28753093924415685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8014395337630716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.751055868484902, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0100920663581037, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0919507685687653, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08478653025014438, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5342859653949212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3082948355940514, enabled: true}
  - id: 10077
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0786829324477814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3185364113864178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0608702134450394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32145871060077624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3343083470517414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9374989230795804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6003227431581526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.503204800035334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2831699642678833, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5092142963475934, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3958598594948168, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31749953931033603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.34018671549054025, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.013926362993431196, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.993418520152556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11726886066842668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2987786511989929, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9632214563475652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.033373614090445425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4148350876533511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7680281123508624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.470400362460897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0444931296064563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22675447106079055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35798910864331096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21573462530566068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23085657520644237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9862760765255636, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8846988261781494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2911404136432578, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.42769865252242045, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3232120890250307, enabled: true}
  - id: 10079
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0786829324477814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.01821982357189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6588772020625198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5122476427289027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0187726349834865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3963138569932001, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.022535426060369235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7436626083898121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2800574907436616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15981108329208998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.025501834358217068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0529599692531444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5274767939306542, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3833750676733651, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.863079089063537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.309802667754419, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7485229262946536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4339332694115001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2660706574677205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5253262377340706, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.388899022842468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6841644158687532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9596187207606511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07366268995070346, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9672879075984644, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7886512622906341, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0935712752260696, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9475067575602059, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1435456092425702, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1514656888533086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.02986937179300428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6425278068547013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5047232587989137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45478677683158397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41021138814948677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49136734257825704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6816257042025025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9571594947870523, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35798910864331096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0682926297399492, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10397843694618847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.079285965506031, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.04066773443377104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1724517898918927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5682778976552867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5093722126989353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 10082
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6416279232270486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9632214563475652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.144305254618528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.024807904506235268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4573881610304006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.851809158399847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0545703520035694, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22675447106079055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35798910864331096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.41571681076842354, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5945426013594823, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23243880923853633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2911404136432578, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8728349817518074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0678535028317224, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2836317549404461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44530652978225405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8233691603036503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1230385023536064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6658035489293674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3963138569932001, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.470400362460897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0444931296064563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30639485714815956, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35798910864331096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4945489893055568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.41571681076842354, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18507717201477125, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8846988261781494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9981924063668048, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3232120890250307, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.021043622869895445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0143459161240731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2605010868059239, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8823779939502596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100089383152849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6092330044119395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6618033716532242, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9946760265962724, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14872818239640098, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.067256744419553, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8414607922650683, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11726886066842668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4894039188356519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9632214563475652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.250272090117142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33694584406812605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.015366226512934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6385651401408564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.470400362460897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48827982085426036, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33805527633912436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35798910864331096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9312256403042324, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.027023852239148327, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.29040397065531537, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8846988261781494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9846579304693002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8443732218833385, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.9126704374190324, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2973198161549258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34074112224310926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07412482695417087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10305189147870039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7681401133792432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3522608197525361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44502388813618765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8780678009353313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.545983501892336, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4945489893055568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8014395337630716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8679120125565718, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47932464652933326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3661525984052023, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18740134203413927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7326624308216938, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0670731205609134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1514059736978286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.038648908924417094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3337973341226197, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08571411366889181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5959004582496943, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8780678009353313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2759584265954881, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0779495789267355, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35701665014582384, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.739765321690816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6495389227178656, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6342741056240193, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.873562698001213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.170933449016369, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0026219372456465218, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.21286962233939, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.457145289329913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8141428563179545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.887383642965327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8780678009353313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5060535848522896, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8823779939502596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.791430009572256, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5927038334062841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.04066773443377104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6495389227178656, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5682778976552867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.7674735498264242, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4894039188356519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6654169537759764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.250272090117142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33694584406812605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1202769392380005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6385651401408564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7516357285645286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.218329790681235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8632125214506403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11291421450072747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.027023852239148327, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.29040397065531537, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8432849193562488, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23243880923853633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.038701473438258, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.873562698001213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6203049219005288, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6416279232270486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34074112224310926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4010908439103806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10305189147870039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2603223311491224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7247703854262268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.724659831672816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5270567054394737, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6159068066889185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6181162816664183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8679120125565718, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.739765321690816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0880238594933656, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9981924063668048, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8728349817518074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6998696953804449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34074112224310926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5950588423217398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10305189147870039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6385651401408564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10576351211537893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32991803818567567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.724659831672816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08030866412019286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8127974157036489, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8014395337630716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8679120125565718, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.739765321690816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9153737490948337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5342859653949212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3082948355940514, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5740867207293067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6806283038729068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3889108663379591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8144997636479976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9170734781745602, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.677473081397833, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6092330044119395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5930559991090163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.267725154933235, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11726886066842668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6654169537759764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0029666655085568983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7475788592770992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1441832130354834, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.470400362460897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0444931296064563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4745498185710078, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5189322626137716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.41571681076842354, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9554441625295325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19950499991163098, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.675216342844089, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.038313408668232, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5093722126989353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2366568742289306, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2852577172132151, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2933105734912878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0029666655085568983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941915079333283, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1441832130354834, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0172589657399225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9589246347827171, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22675447106079055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0929338964551949, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37848345228565194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5386464214089144, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9554441625295325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23243880923853633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.037479974641285274, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5093722126989353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.013803506206946814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7535513452753477, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06464274629889968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9962295544194517, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.887383642965327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3274866566286801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.724659831672816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08030866412019286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4970041097377811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35701665014582384, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6495389227178656, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5342859653949212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3082948355940514, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3551267174806801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2638163520926665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0909625040866096, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05535126703865048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9596187207606511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.042521354837380315, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6676339904096942, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8216701746514405, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5172446752135493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3100773581893963, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4280065628305434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5047232587989137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37252063617138026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23576052608104886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0143459161240731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31689209424642206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49136734257825704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22675447106079055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8823779939502596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37848345228565194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10397843694618847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.079285965506031, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.04066773443377104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9446172737866513, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5682778976552867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7641143221458324, enabled: true}
  - id: 10098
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
      - {innovation: 0, source: 0, target: 5, weight: 0.16108219903230553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4870551296263458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12196822765984816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08571411366889181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41362146552922724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4191250853139612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5672947627453355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1812178403000972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.036220895281475374, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9211313352380578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1404259639313805, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7555797844296572, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1533720853309894, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1729064257006758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44530652978225405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6654169537759764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41848763529510796, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0029666655085568983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1441832130354834, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2348246040023627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0444931296064563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9075789836876265, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5365658904421255, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.604101304741995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8846988261781494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2911404136432578, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5093722126989353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0398224202735213, enabled: true}
species:
  - id: 0
    best_fitness: 0.988774031652978
    last_improved: 5
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10058, 10059, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10090, 10091, 10092, 10094, 10095, 10096, 10097, 10098]
    representative:
      id: 9974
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
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0852055200388318, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.953698663155745, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0794508105957452, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3643552410955454, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2660706574677205, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.05535126703865048, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.887383642965327, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.35798910864331096, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4945489893055568, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.26872975000483934, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.4464324758213671, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.23243880923853633, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.14833814838085235, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 167
    best_fitness: 9.35144591991186e-142
    last_improved: 94
    created: 84
    members: [10025]
    representative:
      id: 9917
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.9792186792503772, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5622543351461036, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.27781792433640673, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.21890648676458382, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.04370438734627334, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.887383642965327, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0756268592265976, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.16122659606599415, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4945489893055568, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.10397843694618847, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.4464324758213671, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5177651055196609, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0080627911641566, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 195
    best_fitness: 0
    last_improved: 95
    created: 95
    members: [10089]
    representative:
      id: 9921
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7892467734645017, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3438786823749365, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.835533796784054, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.33694584406812605, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.05535126703865048, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.10366306453506069, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.724659831672816, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3366976797682534, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.2691213411660942, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.19986219128719418, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.4138123103969687, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5331709177124306, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7374315934482831, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6933690561388122, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.0548206579563484, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.8852254967480981, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.879732616222178, enabled: true}
  - id: 201
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [10010, 10093]
    representative:
      id: 9941
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.6347821237042743, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2923204738464715, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.288749525985252, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.05535126703865048, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3366976797682534, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4519145653492237, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.16403060776114053, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.0050146707889374, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.23243880923853633, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.0548206579563484, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.266492369093084, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6657640452162799, enabled: true}
  - id: 205
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10047, 10057]
    representative:
      id: 9953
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
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.683236198582573, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.2322473180267823, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3438786823749365, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4784564635981543, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.14747539826412748, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2744701766390003, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3673127377757246, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2727169564047727, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.1812178403000972, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.2894267790846029, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6285532896172743, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4480375549972125, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.873562698001213, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.7481407509556406, enabled: true}
  - id: 206
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10060]
    representative:
      id: 10060
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8678498293528946, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.6654169537759764, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.780271845863513, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3337973341226197, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6052586943016289, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4768132158215814, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9076206087386776, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.1773631960123757, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5672947627453355, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.1812178403000972, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7381516603747512, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.77241501418208, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.739765321690816, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.0810426079998599, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.7875260367027606, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.492659048452575, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.7481407509556406, enabled: true}
  - id: 207
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10099]
    representative:
      id: 10099
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.1729064257006758, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.44530652978225405, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.6654169537759764, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.41848763529510796, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.0029666655085568983, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.1441832130354834, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2348246040023627, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0444931296064563, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9075789836876265, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5365658904421255, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.604101304741995, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8846988261781494, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.2911404136432578, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5093722126989353, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.0398224202735213, enabled: true}
champion:
  fitness: 0.988774031652978
  generation: 5
  genome:
    id: 599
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4360303938260477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3898393259027805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100089383152849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6092330044119395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07800604677553813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.267725154933235, enabled: true}
history:
  - [0, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 19, 2, 6, 20, 0]
  - [1, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 100, 5, 6, 20, 0]
  - [2, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 200, 6, 6, 20, 0]
  - [3, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 300, 11, 6, 20, 0]
  - [4, 0.0006252150377478516, 1.8756501732164876e-05, 0.00010665368697709771, 0, 457, 1, 6, 20, 0]
  - [5, 0.988774031652978, 0.009900244617284736, 0.09838055616384589, 0, 599, 1, 6, 20, 0]
  - [6, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 600, 1, 6, 20, 0]
  - [7, 0.988774031652978, 0.009887949397492895, 0.09838175297176276, 0, 700, 3, 6, 20, 0]
  - [8, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 800, 4, 6, 20, 0]
  - [9, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 900, 2, 6, 20.01, 0.01]
  - [10, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 1000, 3, 6, 20.07, 0.06]
  - [11, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 1100, 5, 6, 19.95, 0]
  - [12, 0.988774031652978, 0.009887786873686936, 0.09838176928511776, 0, 1200, 8, 6, 19.82, 0.01]
  - [13, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 1300, 3, 6, 19.73, 0]
  - [14, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 1400, 5, 6, 19.91, 0]
  - [15, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 1500, 3, 6, 20, 0]
  - [16, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 1600, 3, 6, 20, 0]
  - [17, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 1700, 5, 6, 20.01, 0.01]
  - [18, 0.988774031652978, 0.009887740336198868, 0.09838177396122066, 0, 1800, 7, 6, 20, 0]
  - [19, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 1900, 11, 6, 20, 0]
  - [20, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 2000, 8, 6, 20, 0]
  - [21, 0.988774031652978, 0.01977548063318809, 0.13842836443139817, 0, 2100, 7, 6, 20, 0]
  - [22, 0.988774031652978, 0.00988774034716863, 0.09838177396011819, 0, 2200, 3, 6, 20.01, 0.01]
  - [23, 0.988774031652978, 0.017388342905403042, 0.1228832385125742, 0, 2300, 5, 6, 20, 0]
  - [24, 0.988774031652978, 0.009887740316529784, 0.09838177396319775, 0, 2400, 3, 6, 20, 0]
  - [25, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 2500, 6, 6, 20, 0]
  - [26, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 2600, 3, 6, 20, 0]
  - [27, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 2700, 10, 6, 20, 0]
  - [28, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 2800, 7, 6, 20, 0]
  - [29, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 2900, 8, 6, 20, 0]
  - [30, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 3000, 3, 6, 20, 0]
  - [31, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 3100, 5, 6, 20, 0]
  - [32, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 3200, 4, 6, 20, 0]
  - [33, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 3300, 4, 6, 20, 0]
  - [34, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 3400, 7, 6, 20, 0]
  - [35, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 3500, 6, 6, 20, 0]
  - [36, 0.988774031652978, 0.019775480633059558, 0.13842836443141715, 0, 3600, 4, 6, 20, 0]
  - [37, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 3700, 3, 6, 20, 0]
  - [38, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 3800, 6, 6, 20, 0]
  - [39, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 3900, 7, 6, 20, 0]
  - [40, 0.988774031652978, 0.014427126526048177, 0.1078387759242045, 0, 4000, 3, 6, 20, 0]
  - [41, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 4100, 7, 6, 20, 0]
  - [42, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 4200, 9, 6, 20, 0]
  - [43, 0.988774031652978, 0.01977550053978446, 0.1384283615877408, 0, 4300, 6, 6, 20, 0]
  - [44, 0.988774031652978, 0.01038466360699884, 0.09845604549312012, 0, 4400, 5, 6, 20, 0]
  - [45, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 4500, 1, 6, 20, 0]
  - [46, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 4600, 1, 6, 20, 0]
  - [47, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 4700, 6, 6, 20, 0]
  - [48, 0.988774031652978, 0.009887740316532128, 0.09838177396319728, 0, 4800, 9, 6, 20, 0]
  - [49, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 4900, 4, 6, 20, 0]
  - [50, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 5000, 4, 6, 20, 0]
  - [51, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 5100, 8, 6, 20, 0]
  - [52, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 5200, 7, 6, 20, 0]
  - [53, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 5300, 9, 6, 20, 0]
  - [54, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 5400, 8, 6, 20, 0]
  - [55, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 5500, 10, 6, 20, 0]
  - [56, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 5600, 9, 6, 20, 0]
  - [57, 0.988774031652978, 0.009888068909502862, 0.09838174099268139, 0, 5700, 8, 6, 20, 0]
  - [58, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 5800, 5, 6, 20, 0]
  - [59, 0.988774031652978, 0.009887949397492895, 0.09838175297176276, 0, 5900, 5, 6, 20, 0]
  - [60, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 6000, 7, 6, 20, 0]
  - [61, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 6100, 3, 6, 20, 0]
  - [62, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 6200, 5, 6, 20, 0]
  - [63, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 6300, 7, 6, 20, 0]
  - [64, 0.988774031652978, 0.009887740316532702, 0.09838177396319718, 0, 6400, 5, 6, 20, 0]
  - [65, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 6500, 2, 6, 20, 0]
  - [66, 0.988774031652978, 0.009887740316544675, 0.09838177396319589, 0, 6600, 4, 6, 20, 0]
  - [67, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 6700, 5, 6, 20, 0]
  - [68, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 6800, 4, 6, 20, 0]
  - [69, 0.988774031652978, 0.009887740316529866, 0.09838177396319774, 0, 6900, 5, 6, 20, 0]
  - [70, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 7000, 7, 6, 20, 0]
  - [71, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 7100, 6, 6, 20, 0]
  - [72, 0.988774031652978, 0.009887740316532279, 0.09838177396319725, 0, 7200, 5, 6, 20, 0]
  - [73, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 7300, 8, 6, 20, 0]
  - [74, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 7400, 5, 6, 20, 0]
  - [75, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 7500, 5, 6, 20.01, 0.01]
  - [76, 0.988774031652978, 0.009887740570999667, 0.09838177393762228, 0, 7600, 4, 6, 20, 0]
  - [77, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 7700, 9, 6, 20, 0]
  - [78, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 7800, 5, 6, 20, 0]
  - [79, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 7900, 8, 6, 20, 0]
  - [80, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 8000, 6, 6, 20, 0]
  - [81, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 8100, 7, 6, 20, 0]
  - [82, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 8200, 4, 6, 20, 0]
  - [83, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 8300, 4, 6, 20, 0]
  - [84, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 8400, 3, 6, 20, 0]
  - [85, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 8500, 7, 6, 20, 0]
  - [86, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 8600, 9, 6, 20, 0]
  - [87, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 8700, 4, 6, 20, 0]
  - [88, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 8800, 9, 6, 20, 0]
  - [89, 0.988774031652978, 0.019775480633059558, 0.1384283644314172, 0, 8900, 7, 6, 20, 0]
  - [90, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 9000, 4, 6, 20, 0]
  - [91, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 9100, 8, 6, 20, 0]
  - [92, 0.988774031652978, 0.009887763677656022, 0.09838177161559063, 0, 9200, 4, 6, 20, 0]
  - [93, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 9300, 5, 6, 20, 0]
  - [94, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 9400, 7, 6, 20, 0]
  - [95, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 9500, 7, 6, 20, 0]
  - [96, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 9600, 9, 6, 20, 0]
  - [97, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 9700, 6, 6, 20, 0]
  - [98, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 9800, 5, 6, 20, 0]
  - [99, 0.988774031652978, 0.009887740316529937, 0.09838177396319772, 0, 9900, 7, 6, 20, 0]
# checksum fnv1a64 26fa904c18dd4938
