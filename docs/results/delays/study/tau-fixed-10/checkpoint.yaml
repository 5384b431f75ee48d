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

rng: 7110653632181439042 8535881263882590883 15391321791379636739 8826780184382584791 3624260205136679794 4164395533081354490 573219795238631813 14696180846680094414 1221468809739809333 12069264588211518618 11456279098020478673 11722036327286362907 12943839423602315377 13767657260894772898 4330147791646782610 5837552060635733114 15892843584309142112 12010827242716558249 13012112833425779381 16492384474955437908 6560857076501923741 16491073540635139606 17161863997748521523 9709675185498185156 8231039050574644767 8529143684208437471 3925036342993530947 896994034163841609 4239679539088317621 86685013908073027 11979247513881775883 2012419012569521406 1932421839538666784 15089494875465052359 12056861458129056510 11395538550947244515 1322712204012182245 14756277264670609662 5597696120824722033 10327861723462416637 15557371993066288769 17179020755435430701 4739126887033209895 1568095526134812131 8782272286664621184 17638640590922359747 5443719115407500872 2227113341393271868 18098604534385481209 18008732967359639341 3923347003808821327 14818883756248916657 5499320619244266120 1546653362845081425 12666307706421512766 7313337241464867926 12405564259929049232 13439139773046614170 5030886288768816536 2125493377215760569 2997193823384869824 904113126105403069 10547224360298876433 2064323227277867051 3296334117881100217 16238589598119537198 8463188762541509084 10611598425320091696 5034974461698955248 1701009180849791880 15571686896301692013 7672445547395127912 785652563290382184 17796719187364044960 13393352999364330044 9987763242548765345 563699947579089082 6905854972799508103 15433746661534417847 4396194194748928684 15362260942119363337 4287331488209091152 13245378736036407794 7289573733625507166 1051068821225429288 9229874338197526173 8275797752716732041 2110470505720230323 2460947966667733818 8314433438995392102 14178365647934148297 9997933239565432228 11975314787405836589 4156981598597862705 3780269557209861650 17532281394187522392 15455760832131982693 1943277718006100957 8911407373784470457 17312620937001605 18141906626780783204 9988487213888000853 2564417896305663540 14030959027906862286 12877721044908800115 4213944688133602678 9734592448101994849 8381713488426973708 10813729158077914786 11374633953639598245 8184105065419991699 4742350252023607583 14355317240877289881 1155300274122306578 14493847184121649618 507631638460194876 3878098860938847104 16129167215269116312 13421992537475916811 16675773010493578816 9717624569392871751 15470954903981932089 15802427805926394364 6156526127324321846 12397654698146526488 10618515547764249023 14818480591829588847 7871841167523270916 1575152550832459315 10763356721991528833 10851074352426092881 12713194120862944776 15379071924825639747 2991092522900054471 12831819036968871831 1673655957554946929 15894819397294664583 109213163649432114 7533814259917168464 13936548719601086349 3957153174486841213 5087034468795165924 2781006756479767391 18369664799780564222 1169209203995668729 9510079496762116673 15125865961861634660 12001853752364552560 13288905653310201761 4989951615893171806 14091463230912313150 17993269667152349788 12021034838629323969 8490354426044426084 12682018438857126451 16394657372432215829 4795896732677767094 13943995068520751114 4813716863912077270 16568681306765729210 5049529127786368264 14571678212186869069 6966677953597315838 2837144019275661982 2079320304508304157 5681945186863156972 8980833196122926602 12569886462715520062 12885760231156188570 2126111160279045703 8221185219095240263 8401093445920888372 217566704815850039 11396477497311701009 7188267270353758373 8400360656335975404 14429651029337702086 8259443189758628829 12490831770304996545 137514677155642073 15539421107987846732 16433874176320955825 4239726878276235790 7524578992318513551 13075250038686237850 3386092956794433095 11228823598403441830 7128887673284143526 8823674964278579594 3564326729737867161 8368194936056179660 13628321073703242125 11950934633054069850 11782348625487564695 304589696575723160 6183747283752476687 8179738211289936879 16650156284276431059 6740025368835377144 5339434767189956400 9196781284270057900 5436502756349172359 13037067178718203263 5368966054970778754 10323701208999688338 17229974771714645271 5247146053820329417 10377060550961474880 16804891052647473052 2934368113576506554 15651675872228901630 6491772278315491945 15893861084475155594 6762003616203796121 5081489284414306846 7623473057229836842 18354880507851726175 17652655591345654291 8893354553150499758 16496955456112861908 11422619083127807888 5239688848569204070 16228541796082282945 13977603272796962833 4136927299153183014 9931565333598207169 2009307342877533633 18324970283732678381 17409910858665970269 13252776468046630533 13137606864902293718 5119142531043996040 253560295869012843 15208476813717074727 14148386790645036641 18172331437898227159 13976450796839330993 14528097320853053367 7192633342027139918 9370917275796882689 13414814379433835372 15077333446614315470 15456140960985888786 5021999137600890287 13754314787307683280 1669926915279114497 15839933265627843184 6581989035600145708 422362432843052415 7997487649203762185 7770717893143160305 9265317744064900343 15377081084383541441 5178136786037781876 3114830936509075572 8424355454791739867 15400311776027780190 11284973045750687990 1800904673364871372 13021804285148854954 7960598937865383507 9018479642011902374 4445428469966310145 17079850538553801868 11947161656707618218 7504118775212102013 9324983922242094219 6003555374255603767 14054064537077576208 4495321563350583799 3036958140328144114 17157173275119183984 9476664166801631852 12135703825816797641 15486126464417939441 7695438877316809249 9136172337592154928 4746298027789375752 16848419393536532521 11140454427017978539 13920874264965640975 11094384556773275930 7920933857519483593 15366034539093425815 9055286174580830348 11540823009512622392 12920863233341929613 15752786265519653745 14168230417510911222 5190787013274055196 9724045662210266426 10266901245616921979 10801196554035534319 642222388678070192 9641050295067314793 3004896654297991213 5969900713545138978 7573878974293064616 6064864853341338595 1456936646023155011 3039546452378925695 12844100968023827148 14271976856246917481 9503546209660148448 16890755166281246977 17628807706508729051 2289739255678471313 11275162647476836275 9118727083563695300 14594840018351708279 3682415915920723456 16233176461157968436 22
next_genome_id: 10100
next_species_id: 157
threshold: 6
innovations:
  next_node: 16
  next_innovation: 34
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 14, 30], [0, 15, 32], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [1, 11, 24], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 13, 28], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 12, 26], [9, 6, 21], [10, 7, 23], [11, 8, 25], [12, 7, 27], [13, 7, 29], [14, 7, 31], [15, 8, 33]]
  splits: [[0, 7, 14], [0, 8, 15], [1, 6, 9], [1, 8, 11], [2, 7, 10], [3, 7, 13], [4, 7, 12]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7368859712040036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.108527513035698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47499764658820065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8113464232989891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7372155682875496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0204827496178015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0621180929525467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14693731925047443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26590611962516303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8485194744432494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0259647943253905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.025281184779556543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.034550761289683, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.192424971379382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.108527513035698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6695215927090667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8113464232989891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0791367569459163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4157574520182394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1368420359355993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3592762112845297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3919127588671889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.040735171745992116, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7083460066417828, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.414862179753902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.025281184779556543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5302516446584766, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7368859712040036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.108527513035698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47499764658820065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16041956111897848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8113464232989891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7372155682875496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2002198028054856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.202599102661511, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14693731925047443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26590611962516303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6908448923502795, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0259647943253905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.025281184779556543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1871270969665737, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7368859712040036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.108527513035698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6695215927090667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5646234055500835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.002482576566882444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2591436885808003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.971019144712776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9001428135259137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5251976783331869, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3919127588671889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1454560427924148, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5041924325074907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8485194744432494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8761247528846325, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.645413719677887, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2147300039469078, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5813988467715558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.058122388368526, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.256285581491694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.108527513035698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40713544365074184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8113464232989891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7372155682875496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.306803050541749, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0621180929525467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14693731925047443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.002650153665531285, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3491427365019727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8485194744432494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2122573971516297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5064041683153201, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.025281184779556543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4299338159432238, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285943020237475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.250634310077704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0623157601807938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6398640845925034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.002482576566882444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2591436885808003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.175099521657206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0696067089505576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5254143193801548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3919127588671889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5041924325074907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43362409083003006, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7083460066417828, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.165367042617903, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.387207205173394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.845576519037618, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285943020237475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.537821354504991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6695215927090667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.002482576566882444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2591436885808003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.971019144712776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0696067089505576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5254143193801548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3919127588671889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5041924325074907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49865000892930933, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7083460066417828, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6837515015571064, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.845576519037618, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7368859712040036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5240249544440354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32415804699304407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8113464232989891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6634732654058904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0861502724944643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9001428135259137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14693731925047443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4166590247759734, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2813331580360747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8485194744432494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9798929662655569, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3382023544739916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11285297206773548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09278053335811497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5302516446584766, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7368859712040036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0622873130938773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6874145427096092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32415804699304407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8113464232989891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48291066665204974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.886943163894044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9001428135259137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1213170236911947, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26590611962516303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5253221070099209, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8485194744432494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0259647943253905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9259013619387062, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.025281184779556543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5302516446584766, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7368859712040036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.108527513035698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7883642583257671, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8113464232989891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3535163098220888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.832320045393641, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9423207607403128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14693731925047443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26590611962516303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.826332175210277, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11933911194410145, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4265246956322098, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0259647943253905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.025281184779556543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5721496177197354, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7368859712040036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.108527513035698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.011288948810958599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4657759299193283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4998411568507928, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0493964925715735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.277189878174275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0621180929525467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8404664389118188, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3574965452134809, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8485194744432494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0259647943253905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1915321541017345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2559403300414871, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.034550761289683, enabled: true}
  - id: 10011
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285943020237475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0623157601807938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6695215927090667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.002482576566882444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2591436885808003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0044632709403567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0696067089505576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5254143193801548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3919127588671889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.019902189623674, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5041924325074907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3735757006033178, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7083460066417828, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6722503902680239, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.387207205173394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.927905072377794, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2505283890363352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0623157601807938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.050593404232009975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5658365354284786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4214854095542835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.971019144712776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0696067089505576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5254143193801548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5581497921277991, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5041924325074907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49865000892930933, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7083460066417828, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.999778073096653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.270379695770942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.845576519037618, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285943020237475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0623157601807938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5519008819820665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05252849606681304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2591436885808003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0204827496178015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4332955730977337, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5254143193801548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26590611962516303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6833205195551877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0259647943253905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.025281184779556543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.3940053402827997, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7368859712040036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.108527513035698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47499764658820065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1214923120444897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8113464232989891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9514548454667731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0204827496178015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0621180929525467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14693731925047443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.505112132755615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24634409213163205, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.40220128045409237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0939550987947062, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24082358082783134, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.034550761289683, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285943020237475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3666505324069953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0623157601807938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1886476929475625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2870720740046244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7458512578109462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.094298715958798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1006207906863412, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5254143193801548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1092067134365702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2794444932059053, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9465996224945521, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49865000892930933, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7083460066417828, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.387207205173394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.845576519037618, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7368859712040036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9660138696637581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.108527513035698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47499764658820065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8113464232989891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7372155682875496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6009143019265518, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0621180929525467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14693731925047443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26590611962516303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.014763750924056962, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8485194744432494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0259647943253905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.48004791157119886, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.034550761289683, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285943020237475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8123519708866163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.108527513035698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6695215927090667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8113464232989891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7372155682875496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0204827496178015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0696067089505576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5254143193801548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.003826343873032323, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.774320778040575, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6010846469874151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4348743409592823, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0259647943253905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.025281184779556543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.034550761289683, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285943020237475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0623157601807938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6695215927090667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.002482576566882444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7727048752278909, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.832320045393641, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9001428135259137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9228391409835811, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7169281398073999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8485194744432494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0541341891040235, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7083460066417828, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1383317835677496, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6821266867671684, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5302516446584766, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5560825889772459, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.108527513035698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32415804699304407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8113464232989891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3535163098220888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.832320045393641, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15147824551151245, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14693731925047443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26590611962516303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5619814431433221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8485194744432494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7583055772179172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0259647943253905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.025281184779556543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.386731663549458, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.588241225530775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.516753754129611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.108527513035698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47499764658820065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5930144076511805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.167257507319288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7372155682875496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0204827496178015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8734125392773905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14693731925047443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26590611962516303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0762434606776932, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.791010983583763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6737629332453822, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.034550761289683, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285943020237475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0939183508676726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313943776853213, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6695215927090667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35476564195772037, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.002482576566882444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2591436885808003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.971019144712776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0696067089505576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.432960612643289, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4455388649106917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2384298179705917, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5041924325074907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49865000892930933, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7083460066417828, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7296846641681782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3350902772752254, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.845576519037618, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285943020237475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9787520319484925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0623157601807938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6695215927090667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.002482576566882444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3640451782016725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3819754510195281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9001428135259137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07790066960857023, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3919127588671889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0075180228502751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49865000892930933, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6149413408559476, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.025281184779556543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.216277662468623, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7368859712040036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8230490310978451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.108527513035698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47499764658820065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8113464232989891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13270302890253804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2814489891567824, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0621180929525467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25397536604903204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4995055007030538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12773937294595666, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8485194744432494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.117401737606499, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8347393871501845, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3116464890427856, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.025281184779556543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.405434330893488, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285943020237475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9167515193715146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6695215927090667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8113464232989891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2591436885808003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.832320045393641, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0696067089505576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5254143193801548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20271331343689142, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8485194744432494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6665538872886398, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0259647943253905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.053000262170238954, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2894053855135876, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1694036000066096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3874134253912187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6014671906213984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5673793228336226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4746969575099965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7174294143658715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6992215203313448, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37544717387015236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935655918606479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1123294438141615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.843130055184061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5694212508371154, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.818358168081541, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9727444450820624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8021468340376646, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0728729587085475, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1694036000066096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3874134253912187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6014671906213984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12473241499228138, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6082779790755394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.245731103290466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1472610349712848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3352073420318692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.633947217678626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08052051594991533, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1123294438141615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.843130055184061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4368971504725305, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.818358168081541, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9727444450820624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5870633231695696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.094341408904573, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0728729587085475, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1694036000066096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.23826970259891, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6014671906213984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40415633105728344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4746969575099965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4460422088016278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9961439285050608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37544717387015236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935655918606479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6671865256551383, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3046817798272894, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.843130055184061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7730946279474282, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5694212508371154, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8609440292178236, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9727444450820624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8021468340376646, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0728729587085475, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.454707216458987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3874134253912187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3826208238595508, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6353707651961663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3001288416246553, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.703715674863872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1472610349712848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37544717387015236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.633947217678626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3988987026580541, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3070453426733833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.843130055184061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4368971504725305, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.818358168081541, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.68953761740324, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9727444450820624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5506657195704265, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2131146687891623, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1590609695783003, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.454707216458987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3595189411503712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3826208238595508, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6353707651961663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0858042305824303, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.245731103290466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1472610349712848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37544717387015236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.633947217678626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20246670589058535, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.045774023643494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7130450377104576, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8163095842713026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9242447545867264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.6448291319455537, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.89691025470545, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9727444450820624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5870633231695696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.094341408904573, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4235362739334087, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6887014402665967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.198691415210404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9146293526984468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5933450793035735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7986199870096735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5617476133556423, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.052541717234076885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2203617060534127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7735682765043688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.473967051990585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6975825056431119, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3159148675198193, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.15907594201198, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0956597757764377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2270559997115467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05152579132096034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7816237394070176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.977244904331218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5617476133556423, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7702056283444553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4988514977740173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.62063921161138, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5873337747663574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9693855836155874, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3159148675198193, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.6112088046131836, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0429475673291215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7491894896159987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6887014402665967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1775828432947849, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.198691415210404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9146293526984468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3241510818042324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2458557819435505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5617476133556423, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2936842511899739, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.27485459851803123, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7735682765043688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.201708293148723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5873337747663574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6858996388719506, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.607583660509068, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8277336182139656, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.198691415210404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14425500670476107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5933450793035735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.07811710796382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40827462331302944, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3307437902173396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8044819275095494, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7735682765043688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.201708293148723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6194913447790922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5147750462091072, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7246090285909821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.15907594201198, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0064814415017977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23003619567011047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8333606033683861, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012256631504049098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3644075015681416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5242905664973083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1717438594776317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0303292791688565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5165754870496733, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.201708293148723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6975825056431119, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.015768089441698385, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.560205022355731, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.15907594201198, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13105842136260026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14425500670476107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2417531840789293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.07811710796382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04032652938252246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9628853471923199, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6026912976517333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1329467945738435, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21195304308054297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.201708293148723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2150198788588953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0213197293305707, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4062308340061818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1200756431248813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2415921483115493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.198691415210404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9146293526984468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2422997420550101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7986199870096735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5617476133556423, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.052541717234076885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2203617060534127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7735682765043688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.473967051990585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6975825056431119, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0213459836791616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3159148675198193, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.15907594201198, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7123619131147785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1520349134837075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7816237394070176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5517935713565536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19333165262743277, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0923573709849472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2651693298467037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.314419231230202, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.28317451068870103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.334388311260814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5873337747663574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5747738256211502, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7118823476671645, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9922805759854281, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1449262542009686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05152579132096034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7816237394070176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5242905664973083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19333165262743277, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7702056283444553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8712176545197645, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5923744053031188, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4988514977740173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.142857668756043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5873337747663574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11354240216415257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7118823476671645, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6839104712614155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.315685665786928, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05152579132096034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7816237394070176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5242905664973083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6567552629364716, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7702056283444553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8712176545197645, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4988514977740173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.142857668756043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5873337747663574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05445224380389602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11354240216415257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.795188301337067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7118823476671645, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3577555156873211, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13105842136260026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14425500670476107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2417531840789293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.07811710796382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29862086786514325, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9628853471923199, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8712176545197645, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18263751373764148, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.13241563914770177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.201708293148723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0059976661346197, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.28538783963404685, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6137914001426537, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9479504576407205, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5175837299775088, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0769398579831366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13105842136260026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14425500670476107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7816237394070176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6165003969675142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19333165262743277, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9628853471923199, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8712176545197645, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3019322969590623, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21195304308054297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.201708293148723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5873337747663574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1148917154094478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1735017279546724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0869266812819602, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.586587806905501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0431998788638595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.269069587235647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012256631504049098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.529175673420207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5242905664973083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19333165262743277, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0303292791688565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6694995885310919, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.42528384468022506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.142857668756043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5873337747663574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11354240216415257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7118823476671645, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.349413927887494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1592452842346801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.269069587235647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1302719638285603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3394141449061627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5242905664973083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1717438594776317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2328769276248606, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.19979125663796582, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.142857668756043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7684659915682488, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.006008026590063498, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8450545204526665, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7118823476671645, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.516112633538793, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.877077405839833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37118979016149123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7413884205339234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6139674418748051, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05152579132096034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5933450793035735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5242905664973083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19333165262743277, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.052541717234076885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4107076547715165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4988514977740173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.142857668756043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5873337747663574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3159148675198193, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.15907594201198, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.171016810026761, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5123607283127293, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.269069587235647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14425500670476107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4143760903459803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2671797290427054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40827462331302944, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.44613234007451064, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5005563119794867, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.02952278680386622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.564882890172383, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8734901163158532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46855687808100877, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.925341966933308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.307676558562715, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5307683792218951, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.764489422519717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5949222262247504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37703091645443465, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.011622300683151, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5242905664973083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9956205748789011, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.626791135371681, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.783995305543089, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.19979125663796582, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.3030065698175965, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08452731876944919, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1010613340058764, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2038117793303988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7118823476671645, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.031721027666459456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.269069587235647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012256631504049098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0022137073451587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.07811710796382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1717438594776317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9628853471923199, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8044819275095494, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21195304308054297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.104843135597545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8734901163158532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7682737873849217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0213197293305707, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4854427629561324, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47292453657363637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.269069587235647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012256631504049098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.529175673420207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5242905664973083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40827462331302944, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3662845345139765, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8044819275095494, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6722479583816121, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21195304308054297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.201708293148723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5873337747663574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7118823476671645, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2365719445890235, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48250030210794803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.269069587235647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012256631504049098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5260464028973437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5242905664973083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46656266382311135, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0303292791688565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8712176545197645, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.19979125663796582, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.142857668756043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5873337747663574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6205504600231062, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11354240216415257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12242545856137044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7118823476671645, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9302173933322528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3245723704766497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6887014402665967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22040028729355984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.198691415210404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9146293526984468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5719097131709042, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7986199870096735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5617476133556423, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.052541717234076885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2203617060534127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7735682765043688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.473967051990585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.683268823478067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7103329900766981, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3159148675198193, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.15907594201198, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.232902742484992, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3281304564835366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1049790478920893, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3746342015064297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9146293526984468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7288945059694574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5242905664973083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1717438594776317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24336498763048917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.25621373432615924, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7735682765043688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.473967051990585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5873337747663574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7909289010104699, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3159148675198193, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.15907594201198, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2661272112801043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13105842136260026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14425500670476107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.316991408980537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.07811710796382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06911924374292175, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0303292791688565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21195304308054297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.201708293148723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5873337747663574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6870249800161867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7118823476671645, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0483792570770936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2650285324736334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05152579132096034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7816237394070176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5242905664973083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19333165262743277, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7702056283444553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8712176545197645, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4988514977740173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.203012600170645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24058504856000779, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0522188769243042, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11354240216415257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.52772972466836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7118823476671645, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9110566976619603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9446241077739694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.198691415210404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9146293526984468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0669363711819018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7986199870096735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09748085576687848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24685830597535316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8044819275095494, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7916927756115865, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.445048665914553, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.473967051990585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8734901163158532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0213197293305707, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6990439545604696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4566966443417501, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.198691415210404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17670243284605652, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7816237394070176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7986199870096735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19333165262743277, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.052541717234076885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4988514977740173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.9849800580791315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5873337747663574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.15907594201198, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.718374230139734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.835700343855409, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22939327695579495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.269069587235647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012256631504049098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.317623982420165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5242905664973083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4986852604289918, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0303292791688565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.19979125663796582, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.201708293148723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5873337747663574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7538748211836812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6034060438832368, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7118823476671645, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.427024036843042, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.269069587235647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012256631504049098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.529175673420207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7651121457357335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17497894648955295, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0303292791688565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0070349485431316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.19979125663796582, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.201708293148723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5873337747663574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.52462054494854, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6789388524324809, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7118823476671645, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.218822469217543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05152579132096034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5588231782404467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7634209491491406, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19333165262743277, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7702056283444553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7723640701251828, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0091611837939935, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.142857668756043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5873337747663574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8218893032492705, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11354240216415257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3411346978928305, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.042503232039681704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0246850963804837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9292335129818101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8697726612238683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.833628440051779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25705951932305093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4114756900066077, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.061977474894676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3350077603924999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0695961109939236, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.042503232039681704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14829498728655477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0246850963804837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9811688329118184, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9292335129818101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8697726612238683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08212178665627312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.68875987194723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6802803282962286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4114756900066077, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.061977474894676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09363983742473392, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19107387696822276, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.079890313073168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1710351884982535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2421188761177656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0246850963804837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9292335129818101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9065945769266187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.522313346998514, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.995975885976976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25705951932305093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7596174340311352, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.061977474894676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9963184545740111, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.807546267328457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30170357205991205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20267505430520444, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5363739991479906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.983359351654667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3719913171314033, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9065945769266187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.995975885976976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0852569246560284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9774446214464363, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0535490665514913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6652385523781821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12017647683340082, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6238613565511142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.251597321334612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9292335129818101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19024250199801696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.308398215978592, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.833628440051779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9130858913972408, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5539947598101875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.061977474894676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3350077603924999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7696766384475201, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2879096428065755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.293191432461597, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.538021875828466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9126843135710967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6238613565511142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3843428317487345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5160439756034503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19024250199801696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18708667215194863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.308398215978592, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.231772881407653, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25705951932305093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2304476256020576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9850198301984754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3350077603924999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7696766384475201, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1666050609385392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.451086993218791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6238613565511142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05417073167709241, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1677238175147848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9292335129818101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19024250199801696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09377420742425224, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9566827012045578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25705951932305093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9783170105946205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9850198301984754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.21127816346208317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7696766384475201, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.604468497261841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.391626106421234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.805434947027267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11914136100145799, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4809091672288552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7040955712747325, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9292335129818101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8697726612238683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8622007234307175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4850247113122004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9130858913972408, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5539947598101875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.061977474894676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21172118803770254, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41529995388484436, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6091075516789421, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.84051635487651, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3894201550554963, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.431652368857911, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5835780044983636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7066009222773357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25705951932305093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.62935843184058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7262492449266417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3350077603924999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9230922754194207, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.934257824117713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8290472265475646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7005287410923478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7894039206788117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3475343349861434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2640952718506883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2627432761767328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42517661609803714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5160439756034503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19024250199801696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08212178665627312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.68875987194723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.034840633694807804, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6958188905124336, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4398733597609772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09363983742473392, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3566702888198034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.042503232039681704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2627432761767328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0246850963804837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5160439756034503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.014546357208049032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08212178665627312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0140857789136217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1236768407234665, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.596407093433305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6958188905124336, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4398733597609772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09363983742473392, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9836152282326953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1476101011052102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3130214940201219, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9292335129818101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8697726612238683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.982483381590754, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6134859225528715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5539947598101875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6204553701383535, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.16674004356766334, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7465395272119395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6302081207932542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1437429868785467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5160439756034503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19024250199801696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38528682612001675, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4109306181193895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.120625959603318, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.30233325097327096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2304476256020576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.88457454011734, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20223170324741901, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9695485119623938, enabled: true}
  - id: 10072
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.872143832437774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3636763002986787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6186476592755131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6812190780705657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9285435213415558, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8132389149213891, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8697726612238683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.712715952142695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7715372451286115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9130858913972408, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.5449856573186724, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.061977474894676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.16674004356766334, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.042503232039681704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3462307420954821, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7239426714636219, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24031200541001208, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9292335129818101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8697726612238683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08212178665627312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2821261609948196, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25705951932305093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4114756900066077, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.061977474894676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09363983742473392, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0782924341403475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8370154931340843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6438762944191982, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.042503232039681704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5363739991479906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4664650868119151, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7112416026321768, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9800723241475096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.913033998481834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0852569246560284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4114756900066077, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.061977474894676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3350077603924999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6188337733591567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8175212072682474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2513463267654505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1476101011052102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0583988769177344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2691083109837626, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9292335129818101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8697726612238683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.186156339768085, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11414038890125222, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9130858913972408, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5539947598101875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.061977474894676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.16674004356766334, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.858706981501756, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6255384605510987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6179224781927033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.042503232039681704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.265776869560624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.510266235608362, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9292335129818101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8697726612238683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36449555359538666, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.833628440051779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25705951932305093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4114756900066077, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.061977474894676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12659790627886766, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.905495571133216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4684344632257627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7552792934563328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.042503232039681704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9223773578060214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3052891754175353, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8697726612238683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38528682612001675, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.308398215978592, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.833628440051779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25705951932305093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2304476256020576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9089249946458844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3350077603924999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2418051731233635, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7599977887807907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1476101011052102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8724472740678717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9292335129818101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8697726612238683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1690026513611171, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.833628440051779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7074247525933623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4114756900066077, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.061977474894676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4791799485933972, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.017664148181701256, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8456898446629904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1476101011052102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9285435213415558, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5160439756034503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8697726612238683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.8493403708379215, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2640365995597083, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5539947598101875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.061977474894676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13317137865096249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16031433371025638, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38277969744452406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3882263896502821, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8907749042302417, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25256790779990285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9285435213415558, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5088629428235487, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8697726612238683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1215584922931514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9130858913972408, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5539947598101875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.061977474894676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3350077603924999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.042503232039681704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0246850963804837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5882198903052329, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19024250199801696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38528682612001675, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.920722350898886, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25705951932305093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39814347193049504, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4398733597609772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1301816046988486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3464533453678218, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7015388180389865, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30170357205991205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6238613565511142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8075126750554149, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5363739991479906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5160439756034503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9065945769266187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7566951274589238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.308398215978592, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.929060757426827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25705951932305093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2304476256020576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.061977474894676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9963184545740111, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9543731782039866, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.171634311813867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6514499542991811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.042503232039681704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2627432761767328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0246850963804837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8784581716862825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.45947100169547067, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08212178665627312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.68875987194723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15141387642926146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3099116585715942, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4398733597609772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.442173005532698, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8628590122480557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6092128483006256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4693906992328426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8894328453712509, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8661564205647112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9292335129818101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8697726612238683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2845959119100532, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9130858913972408, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1134950194017461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.061977474894676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.16674004356766334, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.261856407942468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759189049436868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6014671906213984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11697333856979064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4746969575099965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7174294143658715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4783163390422689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935655918606479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9237184672725278, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.819441165694484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3820990627436056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5004255734176033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.502002984935572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2871368666568404, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3573648504807045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11697333856979064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30533329852374597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.245731103290466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8935055128515252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9373069187567461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9443611454440838, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.83185322492876, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5840886375296372, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6772863413111743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.807856467433632, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20589688642445014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3820990627436056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6856444385811935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0728729587085475, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.261856407942468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3874134253912187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4809480018383909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11697333856979064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4239817118271823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.431090969084733, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30975956455587694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8872246192617057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2351227480790679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.255759035233367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9237184672725278, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.833658341833256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3820990627436056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5004255734176033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.33187233625960316, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.261856407942468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3874134253912187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6014671906213984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11697333856979064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.392033799382455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39006211082106246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3854911249604508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4404309098822003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0036365254878869824, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6038255882792674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.3407331181955424, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3820990627436056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6856444385811935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9220897183398113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8710081289639947, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5646209910482405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0333257138620278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1351074409546672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30533329852374597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.223993459970732, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335345597032233, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.695319446829753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8872246192617057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.916405341631335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2351227480790679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.568723312246087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3056015233845892, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6179688380257106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.0065397903225595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3820990627436056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6856444385811935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.198047555441122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1388211617846677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759189049436868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3573648504807045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11697333856979064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4746969575099965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.245731103290466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4067976167926618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8935055128515252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072482951123171, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6941167333749483, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.843130055184061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.293289114201127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9365426284960792, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.807856467433632, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8461604490083867, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3820990627436056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03173786616265717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0728729587085475, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0345628830715734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2489204800833902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.39271723063643554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11474786461808278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7124533200443885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4490393871930207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3130529082002915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5997039169356944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2268300061255168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3914333043794977, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.47841866920571274, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0179296300920004, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6179688380257106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.938377033101828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4763171712102317, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05488277112036166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.915359304684013, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6221403415745148, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.261856407942468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759189049436868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6014671906213984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1007598318557077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4746969575099965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.188777027983744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15037840914857314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935655918606479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4892032772354309, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9237184672725278, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9245640218337282, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8537233080008548, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5811456562272426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3820990627436056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5004255734176033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0928232665086006, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.261856407942468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759189049436868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6014671906213984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17457373751046432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4746969575099965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.812230819199562, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4783163390422689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935655918606479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8214828826866571, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9245640218337282, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.819441165694484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.381332470242276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3062543087422912, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5004255734176033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.9365429625803054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.502002984935572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6250930229747735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8050797453874816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1351074409546672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7004995183867867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4490393871930207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.695319446829753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2675545405244457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7011548184431728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5372112699053759, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3358213057655712, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6643909732022083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.938377033101828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.573484280001466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2993164803284589, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7942095683224443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5372571865743955, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.797607732583786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2489204800833902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8403100509861837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8258686153357773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30533329852374597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7323282892084886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3130529082002915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.695319446829753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.117317664221739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3914333043794977, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4236879252868796, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.617203248594659, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2707177644255063, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.938377033101828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2993164803284589, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7942095683224443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4199714315472778, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759189049436868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1763413396838418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11697333856979064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4746969575099965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9056728300921737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4783163390422689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9578480192343628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7011548184431728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8303517133165352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6229197166446263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25100881945521714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.819441165694484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3820990627436056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.263606020619623, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.261856407942468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759189049436868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6014671906213984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11697333856979064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4746969575099965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7174294143658715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7655507615442918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4783163390422689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0338920568057657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.999154924483057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.819441165694484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4091105335520044, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.240352931613477, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6872880267154233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1388211617846677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759189049436868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6014671906213984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11697333856979064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4746969575099965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2792462004809373, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4067976167926618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8935055128515252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935655918606479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.843130055184061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9237184672725278, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.807856467433632, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8461604490083867, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3820990627436056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6856444385811935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0728729587085475, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.502002984935572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2871368666568404, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6014671906213984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17457373751046432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4746969575099965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4490393871930207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3170249044012696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.695319446829753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2675545405244457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5372112699053759, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9245640218337282, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.965774141528244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8007963279336439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5004255734176033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
species:
  - id: 68
    best_fitness: 10
    last_improved: 81
    created: 54
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024]
    representative:
      id: 9908
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9285943020237475, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.07136412499982, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6695215927090667, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.09317202242094023, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.574750614958296, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.6043732440262874, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.971019144712776, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0621180929525467, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5254143193801548, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.3919127588671889, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7532337316591307, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7083460066417828, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3252711356683458, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8087663404458891, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.32008086787107, enabled: true}
  - id: 128
    best_fitness: 10
    last_improved: 96
    created: 80
    members: [10025, 10026, 10027, 10028, 10029, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9974
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.3149746285916763, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3874134253912187, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.3573648504807045, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.0413408909804005, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4239817118271823, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.245731103290466, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.2083183749657778, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6345222641024942, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7939660299381894, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.8982622526852575, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.11102210102637661, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.818358168081541, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.6700669188813944, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.9727444450820624, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6856444385811935, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0728729587085475, enabled: true}
  - id: 133
    best_fitness: 10
    last_improved: 95
    created: 85
    members: [10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058]
    representative:
      id: 9924
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.5337168186136787, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.181012239070121, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.169484671869089, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.1607609639885799, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.209709238377608, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.843381528782086, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.05859079036077791, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8103597952892281, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.1412883721827662, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.364671542844075, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.4988514977740173, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 4.291340506886531, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8265891923257245, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9062176403106524, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.941942383214302, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.15907594201198, enabled: true}
  - id: 140
    best_fitness: 9.013567638048606
    last_improved: 96
    created: 89
    members: [10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084]
    representative:
      id: 9953
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.425616601511273, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.16688885830342054, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4685764024958057, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.042503232039681704, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0246850963804837, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.3351733347193389, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.19024250199801696, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.3462658257131175, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.9570552825752334, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.25705951932305093, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.3119784401198529, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.6392695911023556, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.03135573630441246, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 151
    best_fitness: 10
    last_improved: 97
    created: 96
    members: [10092]
    representative:
      id: 9980
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.06518523858070224, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.2871368666568404, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.6014671906213984, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.1351074409546672, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.30533329852374597, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2890965826444314, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.695319446829753, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.775799108987112, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.2181435492934964, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.3820990627436056, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7942095683224443, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
champion:
  fitness: 10
  generation: 28
  genome:
    id: 2851
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1809548514784387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8714743314628738, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2547730493823865, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3885259574135684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47463519611161, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.048242927319197, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3782640363564663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3775221384872387, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4752727913178938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11012943055646435, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40570386762368066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19724117571742758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.752267941550148, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9013626195638382, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.548801179789763, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0925020850123113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.2093687480686683, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.560946790319107, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6157032314606297, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12943263234307498, enabled: true}
history:
  - [0, 3.0415918442928525, 0.034382502730005725, 0.30359519486567205, 0, 45, 4, 6, 20, 0]
  - [1, 3.0415918442928525, 0.05902375116043182, 0.3825156160824869, 0, 100, 4, 6, 20, 0]
  - [2, 3.0415918442928525, 0.07617030966581774, 0.389147532918215, 0, 200, 5, 6, 20, 0]
  - [3, 3.0415918442928525, 0.08063208599597906, 0.3521031004421522, 0, 300, 4, 6, 20, 0]
  - [4, 3.0415918442928525, 0.09903619536943159, 0.40627332315405235, 0, 400, 2, 6, 20, 0]
  - [5, 3.0415918442928525, 0.10172408164453482, 0.39082366684534514, 0, 500, 1, 6, 20, 0]
  - [6, 3.0415918442928525, 0.1085710381408106, 0.37235554394083303, 0, 600, 2, 6, 20, 0]
  - [7, 4.789738749199363, 0.1726147337851388, 0.6551695406217523, 0, 781, 3, 6, 20, 0]
  - [8, 4.789738749199363, 0.2536569716662255, 0.7603913749066399, 0, 800, 1, 6, 20, 0]
  - [9, 4.789738749199363, 0.26182124590981193, 0.8388349377967765, 0, 900, 2, 6, 20, 0]
  - [10, 4.789738749199363, 0.2505749277751337, 0.7800073044297373, 0, 1000, 2, 6, 20.01, 0.01]
  - [11, 5.7250900570922525, 0.45768785191139566, 1.2520406636684454, 0, 1112, 2, 6, 20, 0]
  - [12, 5.7250900570922525, 0.37668019062598723, 1.0760208879022377, 0, 1257, 2, 6, 20, 0]
  - [13, 5.743138161411645, 0.38162764713203573, 1.1504779905939455, 0, 1310, 3, 6, 20, 0]
  - [14, 8.019519474580177, 0.46749530224430613, 1.3316096837702593, 0, 1425, 3, 6, 20.01, 0.01]
  - [15, 8.019519474580177, 0.36132514125240534, 1.020528574914265, 0, 1500, 6, 6, 20.01, 0.01]
  - [16, 8.019519474580177, 0.6170621540208796, 1.5522733963594748, 0, 1600, 3, 6, 19.99, 0]
  - [17, 8.019519474580177, 0.5091005464356302, 1.3912115204064328, 0, 1700, 4, 6, 20, 0]
  - [18, 8.019519474580177, 1.1861752207896759, 1.9452813089536827, 0, 1800, 4, 6, 20, 0]
  - [19, 8.543453026948514, 0.8979623995197217, 1.9357462694403806, 0, 1978, 5, 6, 20, 0]
  - [20, 8.543453026948514, 0.6980367738786328, 1.604253191538121, 0, 2000, 7, 6, 20, 0]
  - [21, 8.543453026948514, 0.7576314536579918, 1.7176410933018513, 0, 2163, 5, 6, 20.01, 0.01]
  - [22, 8.543453026948514, 0.6712664980347616, 1.7147794891402324, 0, 2200, 5, 6, 19.99, 0.01]
  - [23, 8.543453026948514, 0.9565078684527458, 1.8509926862366752, 0, 2363, 5, 6, 20, 0]
  - [24, 9.7596844829551, 0.9988042183033147, 2.084190353935539, 0, 2437, 5, 6, 20, 0]
  - [25, 9.7596844829551, 1.249995349453174, 2.4347920895366664, 0, 2563, 4, 6, 20, 0]
  - [26, 9.773683679921412, 1.4540988744483463, 2.655416011340004, 0, 2647, 4, 6, 20, 0]
  - [27, 9.773683679921412, 1.2639779603039987, 2.440881659738366, 0, 2732, 5, 6, 20, 0]
  - [28, 10, 1.3399659586763644, 2.336658820761522, 0, 2851, 6, 6, 20, 0]
  - [29, 10, 1.4085248138636481, 2.3487360198940075, 0, 2957, 7, 6, 20, 0]
  - [30, 10, 0.9651417013074195, 2.343295559651186, 0, 3072, 5, 6, 20, 0]
  - [31, 10, 0.9373786692424951, 2.0153372402605467, 0, 3161, 6, 6, 20, 0]
  - [32, 10, 1.1278748517716761, 2.456329558964693, 0, 3262, 8, 6, 20, 0]
  - [33, 10, 0.9399687203103774, 2.1096846902334097, 0, 3329, 5, 6, 20, 0]
  - [34, 10, 0.8378304685775155, 2.4197880358355843, 0, 3409, 7, 6, 20, 0]
  - [35, 10, 1.0638636753560293, 2.7293293520706268, 0, 3509, 6, 6, 20, 0]
  - [36, 10, 0.7569431041573211, 2.1619901839583644, 0, 3623, 4, 6, 20, 0]
  - [37, 10, 1.3005098105065553, 2.8685083282510475, 0, 3720, 4, 6, 20, 0]
  - [38, 10, 1.851024125300903, 3.358447756564043, 0, 3840, 7, 6, 20, 0]
  - [39, 10, 1.512700639215533, 3.21046916421707, 0, 3918, 4, 6, 20, 0]
  - [40, 10, 1.2953621447919712, 2.789217891028335, 0, 4027, 7, 6, 20, 0]
  - [41, 10, 1.0831594746792959, 2.5793901786938895, 0, 4111, 7, 6, 20, 0]
  - [42, 10, 0.746371581047899, 2.067307974436657, 0, 4236, 7, 6, 20, 0]
  - [43, 10, 0.7173439497235915, 1.9050997638700515, 0, 4327, 8, 6, 20, 0]
  - [44, 10, 1.2168392805714219, 2.4441504487129664, 0, 4410, 6, 6, 20, 0]
  - [45, 10, 1.8009989056341067, 3.1611309316815097, 0, 4518, 9, 6, 20, 0]
  - [46, 10, 1.7002187958928192, 3.3358195685595553, 0, 4605, 5, 6, 20, 0]
  - [47, 10, 1.2168196582304138, 2.882067975488815, 0, 4700, 5, 6, 20, 0]
  - [48, 10, 1.6630765754010328, 3.351412450364989, 0, 4800, 4, 6, 20, 0]
  - [49, 10, 1.3703682032631483, 3.0756036691755284, 0, 4900, 4, 6, 20, 0]
  - [50, 10, 1.500228822384559, 3.2188581876348223, 0, 5000, 7, 6, 20, 0]
  - [51, 10, 1.5795608785431576, 3.0108218781948737, 0, 5100, 4, 6, 20.01, 0.01]
  - [52, 10, 0.8356263483465172, 2.2599562122751844, 0, 5200, 6, 6, 20, 0]
  - [53, 10, 1.086973305867329, 2.4519378237641822, 0, 5300, 5, 6, 20, 0]
  - [54, 10, 0.9083858283937346, 2.2409860680778118, 0, 5400, 5, 6, 20, 0]
  - [55, 10, 1.4309288600270405, 2.9761353134992294, 0, 5500, 4, 6, 20, 0]
  - [56, 10, 0.9722993726846036, 2.2090834630531737, 0, 5600, 4, 6, 20, 0]
  - [57, 10, 0.7725474933360766, 2.0215273166626204, 0, 5700, 5, 6, 20, 0]
  - [58, 10, 1.278205337555623, 2.7996246790233905, 0, 5800, 7, 6, 20, 0]
  - [59, 10, 1.1166174208161073, 2.5320035556969827, 0, 5900, 4, 6, 20, 0]
  - [60, 10, 1.255452254086224, 2.597157412298738, 0, 6000, 5, 6, 20, 0]
  - [61, 10, 0.9848877469380352, 2.4127804955155354, 0, 6100, 5, 6, 20, 0]
  - [62, 10, 0.9788023614209749, 2.2536829502409272, 0, 6200, 8, 6, 20, 0]
  - [63, 10, 0.9183984356532986, 2.330311998540601, 0, 6300, 7, 6, 20, 0]
  - [64, 10, 0.7591759606579884, 1.741254907271106, 0, 6400, 5, 6, 20, 0]
  - [65, 10, 0.71348773038424, 1.7457801313320607, 0, 6500, 6, 6, 20, 0]
  - [66, 10, 0.7326794777334699, 1.8935624609103938, 0, 6600, 4, 6, 20, 0]
  - [67, 10, 0.5684963695194307, 1.7389665985245666, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 0.7187249520324893, 1.9552995028420512, 0, 6800, 11, 6, 20, 0]
  - [69, 10, 0.970758848535015, 2.2272044645598106, 0, 6900, 16, 6, 20, 0]
  - [70, 10, 1.162835321111922, 2.4541099099060095, 0, 7040, 12, 6, 20, 0]
  - [71, 10, 1.034099594622209, 2.3164728297016692, 0, 7117, 9, 6, 20.01, 0.01]
  - [72, 10, 0.915795857872462, 2.1289115311025313, 0, 7242, 6, 6, 20, 0]
  - [73, 10, 1.153868377833451, 2.5396783512252536, 0, 7339, 7, 6, 20, 0]
  - [74, 10, 1.1302380778916152, 2.471315969990554, 0, 7450, 7, 6, 20, 0]
  - [75, 10, 0.9321789061649899, 2.300575295130982, 0, 7528, 6, 6, 20, 0]
  - [76, 10, 0.7250820621417319, 1.9803417681075424, 0, 7647, 11, 6, 20.01, 0.01]
  - [77, 10, 1.1028953914910415, 2.3450719366869723, 0, 7707, 10, 6, 20, 0]
  - [78, 10, 1.103563271937995, 2.4368124495894348, 0, 7838, 10, 6, 20, 0]
  - [79, 10, 1.4874985651992174, 3.160073013739867, 0, 7938, 8, 6, 20, 0]
  - [80, 10, 1.5181078679487607, 2.9745807848974657, 0, 8021, 12, 6, 20, 0]
  - [81, 10, 1.9171719389672208, 3.1715836336077077, 0, 8122, 8, 6, 20, 0]
  - [82, 10, 1.4711625890821238, 3.027311816484335, 0, 8200, 6, 6, 20, 0]
  - [83, 10, 1.2748978171780054, 2.8350821559550634, 0, 8300, 6, 6, 20, 0]
  - [84, 10, 1.165312890932679, 2.893661228777846, 0, 8400, 6, 6, 20, 0]
  - [85, 10, 1.808462427675127, 3.1247602401500627, 0, 8515, 6, 6, 20, 0]
  - [86, 10, 1.348493985146889, 2.6864414740753184, 0, 8600, 5, 6, 20, 0]
  - [87, 10, 1.4271229918805053, 2.569827197604083, 0, 8700, 6, 6, 20, 0]
  - [88, 10, 1.5171788099811685, 2.757373046736125, 0, 8800, 8, 6, 20, 0]
  - [89, 10, 2.198500451659915, 3.194664418935928, 0, 8900, 7, 6, 20, 0]
  - [90, 10, 1.7326212758926556, 3.1542861188610245, 0, 9000, 8, 6, 20, 0]
  - [91, 10, 1.3668343346075047, 2.649607607458154, 0, 9100, 9, 6, 20, 0]
  - [92, 10, 2.403245942379137, 3.3787392291090064, 0, 9200, 7, 6, 20, 0]
  - [93, 10, 1.9463494818242486, 3.150080478190967, 0, 9318, 6, 6, 20, 0]
  - [94, 10, 1.843395273625511, 3.0948582529916373, 0, 9400, 6, 6, 20, 0]
  - [95, 10, 1.8463734887123866, 3.109459380572093, 0, 9500, 9, 6, 20, 0]
  - [96, 10, 1.9530849008288649, 3.1392308268550364, 0, 9600, 6, 6, 20, 0]
  - [97, 10, 1.685667630518458, 3.1736409505524596, 0, 9700, 9, 6, 20, 0]
  - [98, 10, 2.2076537213430742, 3.6903476681167167, 0, 9800, 10, 6, 20, 0]
  - [99, 10, 2.1639093078252585, 3.6259803783194133, 0, 9900, 5, 6, 20, 0]
# checksum fnv1a64 0f2f978fb422e4e8
