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

rng: 357755393568353525 6436220897202922058 2673412035291503063 3393089349561660745 16229145324512183836 7732317776324956112 17055882218418985585 16737937296439324164 12037871564224718322 7253543871103001683 16184108009814414628 14592144564800469049 15910018075738776105 16503187972822324509 13072072419618657770 14124756118446935746 12014845758744186421 5848552940801755658 14554609169640392772 10737386970421602734 15715507877384629319 5988452811070217246 14290611994068218087 8169374317461153644 15506500260418505234 512880553070341783 7726017494525602862 8148094626075731864 10834427351323878015 16428426765459472314 15775223635919196328 9090854741825180291 16637188434678393001 8112114549730156468 4545736142286770465 7864569881906073628 13729786661629321098 13449524945351134537 16774039589318731084 11296165527040053938 388125814257353827 13966179840158388040 7615803397665904040 4492293801074237624 1391121797893257713 14074875783368819543 16268587677493941132 7527479850046693377 3778382822205363001 13059784343709443285 12707104794672397954 6400930156489236917 9385653350896027041 8203607191187841760 16183893576301536864 1003459237402323991 10747298906337434257 2126824195318271843 12201824442000650485 16355241379063941916 8799373385382413918 2194554243421499331 11249253298572269155 5328946872586286847 17783611202913731897 8479165894095671542 17378185154658475579 5442731356686719522 904929874912153646 652943180743879532 8072214113365715494 8924543962825298059 9631363644996839711 12121906362479767199 18169012962719976289 16155118672298966058 6432404020928010745 277845362227875248 15205749603610770073 2325375687366421420 11599490785342463319 10245588375573356471 2044354443591300644 5914753140248601797 12905077576128522498 12653356225950169231 4890586162959224392 11764267054958691707 13752502975885001635 10695471902046331181 15814819238431705163 10666501368047979750 13146771833620489505 12959664487626559499 997640774855371657 13220251949643539318 7161081067319114154 17268506350900753025 18216385315958694229 7726608818508031623 680603559985513043 10306618751169765304 5318918484863746495 8068126934357442245 8503679235778624245 11965611102680310019 9400403948006894857 13816658372739743823 13667188630529839492 7042382975573686034 16672330045872558811 15925944727795546312 13629584618868934646 11646587148958849375 4679867827548497114 2953797503206292657 12643577548135029924 14466129309904253123 6108787441544939440 8609734139516882322 12023343269618337225 13156757089891509018 2521319179902593772 17736896685390142781 408030396567427453 7084008787944132284 9970479067914313761 13637405184876489025 16789130370720962036 11973391688910160532 15843534397594795039 1045533900578173470 5188108255116422391 547826939260167557 18321710191242853155 18086522712433266843 10007532783439240920 7314188202406554267 11620191039712246169 1083693008264381354 15759769904427907390 6942923697131237899 10386870764645688704 12484785098251754755 10722867294862155638 4998915112761066606 1279290835745876571 14999886101871295838 5605211863711724707 652203198087183935 7991021429723641698 8380392391046467588 16242807220293299980 17558818843503986109 16400027108663974214 17225542557013487796 2087817217203992295 10248675496204493834 1436200878008547591 9314184961982363607 6742045538661526421 12033984636684906841 5595802139303686401 4789481210428153818 1818347944907441966 3163008670417514570 15299189352479801954 1021382065400596029 2713286629451229653 4959034663195277283 5199399817906633151 7864505644766573055 14305100940009928969 16782856329742061441 6984223335104698463 17549143448463144542 13758361377868169359 11518407764086792762 14873573549240450407 700571611429473092 3763710273911969411 15381200240857067369 3004822000035596926 10766245072925217923 16056682606334137924 16028182318428456084 6672299270996162115 17900339599223863003 13322948022600383757 2221405200814632393 3141002325118106200 16017735158376195767 13993038528219335033 8738106739554901005 7098030372252473559 11514572554538887126 8174915953119903248 14916867403495737813 10416048532962396434 12376714535633268450 8468214088133133340 5927652076601468395 7674273036081815733 15086247142749777378 13739441714810593939 3286890190518314897 9602528079206978404 7016534413939227858 1593543079126775262 11016269627805880654 1548974126623110618 3101854545643016681 12210144764964555962 1048721231160074877 11170031524951287788 5395068042917832991 6093111233972381209 13891553500432501842 18017369951087878013 5473763214730305004 18325722672104630208 2462595818371489260 18083834827869280016 10172145599312454958 8454731655097405192 14544206345163946792 4459235170884588173 84534794588546369 14543295819439938086 18361001714560326144 16531728040144654029 6794493284426153311 6362717636950123409 7704517572801330940 6474292518752957005 10423525483136501110 8151086916207158494 6672196327108648377 7819799743220383526 10159562191237290787 15216636425714382178 17018351474321214924 13947181890376098169 12755482531830533326 50400139923242588 9780320256182171677 16088123175358976856 14798624586559358932 4349510689854506197 16819800601305918043 17306319345592610164 7400343538846641725 8555943841606649935 13634222101546776400 18340969861325338131 318777293004031763 16321962094804488766 7531992896819148451 302356310664308063 4720318518693675954 17906802502408642296 15168633445660688096 16237716713726782649 4364914917479448129 9940556341067711237 10395302554510583948 3396405999569872236 6577455871950928281 617005447130431583 7177230376798849179 14129773213905059367 14537907290948294017 1925645508115790957 16342270143799039437 10378129589880608854 741719841079194825 4737539232054861789 10155254335126174542 14939590934731859114 17437609312728143788 16166887241632389694 12513705998225386673 17545117690037116095 7267407220821016639 3664904753807342040 18430989922882524026 12251255824382114460 5080680010302229250 15176993991320296502 3012931984113307362 8407493355940752454 11968842837591324932 1685074602438627877 9056315674022882738 5974840029765211114 5879447114594648939 9744210035395979256 2867716496259083252 6430880902041762232 2843696836479032581 2495657060481962806 5360642958033199792 7983431378784995059 12500921756363922044 11594848662347277665 14332874591881723360 2289769529763122269 3493376792451758154 15767148826726284330 15400040508524950658 9573627848942924265 6169645147119173415 159
next_genome_id: 10100
next_species_id: 151
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 10, 22], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [9, 5, 21], [10, 7, 23], [11, 7, 25]]
  splits: [[0, 7, 11], [3, 7, 10], [4, 5, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5900934520917303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6339945963451008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.728568227973899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7875737769835056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6453990375223515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0533264285852773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6102373516296412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6564610107387017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4869078741358566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4508585144592585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5226299375119621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.011021868688065262, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3991544069228543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1602182829479555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.611763127508974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6160231389992737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9330771018821737, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.242318940075982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20590079295127117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.35019307373958153, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5900934520917303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5432522968904363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.728568227973899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9469258474696813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8885130528924703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6254157657625394, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6102373516296412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6564610107387017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6224877344293246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4508585144592585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5226299375119621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6030431908122026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11007784294477929, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1602182829479555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.386677040677264, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.42854615983300826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6013413270620007, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35487148399467894, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20590079295127117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4159769347599032, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5900934520917303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0919484642159678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1487689634265474, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9469258474696813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8885130528924703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8965593475203284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6102373516296412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.328137139054703, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6224877344293246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4508585144592585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5226299375119621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5073383207885047, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.683664254274474, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.460625847017219, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.512545746091962, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2762839209773498, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.920717320657909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35487148399467894, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9412127474038626, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.13965719159143, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5900934520917303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5432522968904363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.728568227973899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1338053903029417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8885130528924703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.60512789293793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7679626943477598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6564610107387017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6224877344293246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4508585144592585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5226299375119621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6030431908122026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5171609971598484, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1602182829479555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17798552628154352, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6160231389992737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4152759856300445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.242318940075982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20590079295127117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6920708995775631, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5900934520917303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15422442699612954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.728568227973899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28314833840218145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6453990375223515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6254157657625394, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6102373516296412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.772875317569815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4869078741358566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4508585144592585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5226299375119621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.011021868688065262, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0185338466357567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1602182829479555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.611763127508974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6160231389992737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.563311697674282, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.250047415941602, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20590079295127117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.13965719159143, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5900934520917303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6339945963451008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.728568227973899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7875737769835056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6453990375223515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0845526395381886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.747449673098059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.958806830584039, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1508453366774942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0615246526913884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.427506610960222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.011021868688065262, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4760000041838515, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.285550575870385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.611763127508974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6160231389992737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9330771018821737, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.242318940075982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20590079295127117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.35019307373958153, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5900934520917303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6339945963451008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.728568227973899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7875737769835056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5217459711188045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9397364392685106, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.803433539838334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.958806830584039, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3334929947007894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0615246526913884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3672433937307399, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.011021868688065262, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.833188900651823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1602182829479555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.611763127508974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7879714600868504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.425687509448523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.242318940075982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20590079295127117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.35019307373958153, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5900934520917303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6339945963451008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.728568227973899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7875737769835056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6453990375223515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0603067101461665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1140890987553491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.958806830584039, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3334929947007894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0615246526913884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18110715279307535, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2658244704820974, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.833188900651823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8196093578396606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.611763127508974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8181708430929726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9330771018821737, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8084115022158294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20590079295127117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5464050623338258, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5900934520917303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6339945963451008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.728568227973899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7496060977022518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8885130528924703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6254157657625394, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1140890987553491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.958806830584039, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6224877344293246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.309414367025708, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.427506610960222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1384848703075065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.683664254274474, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1602182829479555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.6440823837080827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.42854615983300826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9330771018821737, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35487148399467894, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5747580721978688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23805523478303248, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5900934520917303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6339945963451008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.728568227973899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7875737769835056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6453990375223515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0533264285852773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1140890987553491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2545950726682364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4869078741358566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0615246526913884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.427506610960222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1365734991517884, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3991544069228543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1602182829479555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.611763127508974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6160231389992737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9330771018821737, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.242318940075982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20590079295127117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.35019307373958153, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5900934520917303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6339945963451008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.728568227973899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7875737769835056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6453990375223515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9990173539143334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1140890987553491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.958806830584039, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4568020169270353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0615246526913884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.427506610960222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.011021868688065262, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.073375315168073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1602182829479555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4344378403632789, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6160231389992737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9330771018821737, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.242318940075982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20590079295127117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.35019307373958153, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4478772184254844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1357526711987962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.728568227973899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9469258474696813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8885130528924703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.012098569390143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6102373516296412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6325203274689803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6224877344293246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4508585144592585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7548685029687978, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4809999269961354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.683664254274474, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6791325426368373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.512545746091962, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.42854615983300826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.563311697674282, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5173890500085965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20590079295127117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.13965719159143, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5900934520917303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6339945963451008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.728568227973899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7875737769835056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6453990375223515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0533264285852773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7894261607527444, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6564610107387017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4869078741358566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4508585144592585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7698710871455879, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.011021868688065262, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3991544069228543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1602182829479555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.611763127508974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6238623863184513, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9330771018821737, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.242318940075982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7877139341019439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.35019307373958153, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7634658956247677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6339945963451008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4625709834340248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48041390002406875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6453990375223515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0533264285852773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47559147186983225, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2970390192688117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4869078741358566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4508585144592585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5226299375119621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.011021868688065262, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.683664254274474, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17768594170380314, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.611763127508974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11105209572608649, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.563311697674282, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35487148399467894, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2683560892752517, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.35019307373958153, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5900934520917303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20315914448349076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.728568227973899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7875737769835056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18378568578919907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9990173539143334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6102373516296412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6564610107387017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3334929947007894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0615246526913884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.427506610960222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.011021868688065262, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3991544069228543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1602182829479555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2264628581449655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9153567698869516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9330771018821737, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.242318940075982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7228757568616629, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.35019307373958153, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5273920574528909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6339945963451008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9140130643423077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7875737769835056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6453990375223515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0527914401118452, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1140890987553491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5897942422287676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30634373353879374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9657473367570195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.427506610960222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.011021868688065262, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.833188900651823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1602182829479555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.611763127508974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6160231389992737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9330771018821737, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.242318940075982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20590079295127117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.866655338367815, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5900934520917303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6339945963451008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.728568227973899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9096707031919697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6453990375223515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0533264285852773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6102373516296412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7217680384018723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4869078741358566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19192211340008014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4087619741683772, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.011021868688065262, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3991544069228543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1602182829479555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.611763127508974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8405917332559992, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.217597812954618, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.242318940075982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20590079295127117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.35019307373958153, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5900934520917303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5432522968904363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.728568227973899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8457579502899273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6453990375223515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9990173539143334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1140890987553491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.3000635755521297, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6224877344293246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4508585144592585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3887248934826159, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.27142634184156905, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.833188900651823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1602182829479555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.611763127508974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1336661634936878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9330771018821737, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.605901890599686, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20590079295127117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.35019307373958153, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5900934520917303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6778053269206066, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.728568227973899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7875737769835056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8885130528924703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6254157657625394, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5118846283026957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.958806830584039, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4820871048195552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.322174637035517, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40742978567207727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6030431908122026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.833188900651823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1602182829479555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.611763127508974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.42854615983300826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.563311697674282, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35487148399467894, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20590079295127117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9746767317876878, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9329195446585696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9312794716776005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14286297093760458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1443838144098515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2978931768299455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21066043198834927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4810404135004887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1903386808641874, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9262911268012577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38777781935693667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7827957685944565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8706151147469104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.411414598820733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8869336112263277, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22770952410482603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.537170500003313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9790840125374809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8211815940325344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9990642826418568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5931384271300653, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9329195446585696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.060827268810563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14286297093760458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.353648779446322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.03832748377211, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21066043198834927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5840974259703091, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7892867986599571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.246154488541169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2732684674807099, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7827957685944565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8706151147469104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0940968742500607, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1093929485210101, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8716416612414664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.537170500003313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6164721251267333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8647033193840716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4004740204302265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5931384271300653, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9329195446585696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9312794716776005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12920332592958145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.117534029143746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2978931768299455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21066043198834927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4810404135004887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7818017568119846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.781958327905932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38777781935693667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6577401096509254, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7529150093681125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2688486026268806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0184472466379864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22770952410482603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.614984690908355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3290945165761606, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8211815940325344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8227014233969363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5437920936223981, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9329195446585696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.060827268810563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04134914851220947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.353648779446322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424472325228485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21066043198834927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.044061748878789886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7892867986599571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.246154488541169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1082070070794363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7827957685944565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8905903177125505, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.041057290260369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1093929485210101, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22770952410482603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9604323680165678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3429572594387933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8647033193840716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31059147369823803, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8282605659497458, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34890406153698394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5876466507040292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1416437171029642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.353648779446322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11174464716961308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21066043198834927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4810404135004887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8899561749011791, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9262911268012577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39430221088702033, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7827957685944565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8706151147469104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.3318003122216204, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.084905075916439, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09763972682688804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2105663485093556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3429572594387933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8647033193840716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4004740204302265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5931384271300653, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3897489459345644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9312794716776005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4957503971104913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.117534029143746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0628592769714458, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21066043198834927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4810404135004887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7818017568119846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9262911268012577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15121103472649156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7827957685944565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8706151147469104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.18555074315967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0184472466379864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22770952410482603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.614984690908355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.131246246336826, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3103388933884257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.678623772428929, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.148896136916278, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7490696851351966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3297320765543841, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14286297093760458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.117534029143746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9473225022120344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21066043198834927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4810404135004887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1903386808641874, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9262911268012577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38777781935693667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7827957685944565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9886280507038533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.411414598820733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8869336112263277, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22770952410482603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9176737911997845, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9790840125374809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8211815940325344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9990642826418568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5931384271300653, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9329195446585696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.060827268810563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14286297093760458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.353648779446322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3161632272709645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21066043198834927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.044061748878789886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06077080036680593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.246154488541169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23088000612595772, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5542127115688739, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.106470395685104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0940968742500607, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5441595187928907, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22770952410482603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.537170500003313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09572117528234103, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8647033193840716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2668673881232524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5931384271300653, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.343453345306811, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7971554875903175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14286297093760458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.117534029143746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2978931768299455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21066043198834927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4810404135004887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9698489137746084, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8813871339362525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38777781935693667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9338007137289704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8706151147469104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.411414598820733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0184472466379864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22770952410482603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.614984690908355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9790840125374809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21363849570545068, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8227014233969363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5931384271300653, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9329195446585696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9312794716776005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14286297093760458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.353648779446322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.732022101932953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21066043198834927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4810404135004887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7892867986599571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.246154488541169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2732684674807099, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3356995749143885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8706151147469104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0940968742500607, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3284988252659202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13049621184427124, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.537170500003313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9790840125374809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8211815940325344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.32158267193493495, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5931384271300653, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9329195446585696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.060827268810563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14286297093760458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.353648779446322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3161632272709645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02608265557370429, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.044061748878789886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5615390694442082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.246154488541169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2732684674807099, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7827957685944565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5050268877999012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9082591031864358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.347774068836109, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22770952410482603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.537170500003313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.278659961562763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8647033193840716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4004740204302265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5638822231418614, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9329195446585696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9312794716776005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14286297093760458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.643566435550392, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8949393183521521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21066043198834927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.044061748878789886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7892867986599571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9262911268012577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2732684674807099, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1190734542001084, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8706151147469104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0940968742500607, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.18615511107661, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22770952410482603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.537170500003313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3429572594387933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8647033193840716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4004740204302265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5931384271300653, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9329195446585696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9312794716776005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14286297093760458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1443838144098515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2978931768299455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34267096816438936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4810404135004887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1903386808641874, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9262911268012577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38777781935693667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7827957685944565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8706151147469104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9509753767818652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8869336112263277, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22770952410482603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7087046052604764, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9790840125374809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9532613261447598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9990642826418568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5931384271300653, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9329195446585696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9312794716776005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5386810124467231, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9009212785879215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.160328636780125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22336654007139312, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4810404135004887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1903386808641874, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9262911268012577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38777781935693667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4786547954754732, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8706151147469104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.411414598820733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7571515329612236, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22770952410482603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.537170500003313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9790840125374809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0855263697421832, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9578389499876877, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5931384271300653, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9329195446585696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3769771723584294, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6104874833811569, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.117534029143746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3256673697997463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21066043198834927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09419706739587946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7818017568119846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9262911268012577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1760848609768062, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9021890989982275, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8706151147469104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.411414598820733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1640961185133125, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22770952410482603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.0149870190477435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9790840125374809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8211815940325344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8227014233969363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.148896136916278, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9329195446585696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9312794716776005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14286297093760458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.283411179258919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2978931768299455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21066043198834927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4810404135004887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.15963893199877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9307043772006415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38777781935693667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7827957685944565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8706151147469104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.411414598820733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25629901350572626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6419225294707962, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.296612301630018, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9790840125374809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8368426477253178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9990642826418568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5931384271300653, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9329195446585696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9312794716776005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06940682909200724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.312172041966424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2978931768299455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21066043198834927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4810404135004887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7818017568119846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5842223303104794, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21933249712057745, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7827957685944565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8860950174190358, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.489692824544518, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0781635480097358, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22770952410482603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.000856206175551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5013096118077356, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8211815940325344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8227014233969363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.148896136916278, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882098185702633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8324656261026306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5270283421831328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.06217546555423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6453990375223515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9278082837216975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7455045146044625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24549189950768446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8776276922191306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5824276372431563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0589070916338117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7464468040045025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.796628854680093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5330633506118937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5007039944814382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.060393297599685425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.162741918086101, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3779764143461617, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1105030472756037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3890413423807635, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882098185702633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8324656261026306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.737537703976874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.06217546555423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6453990375223515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9278082837216975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5677249076055215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24549189950768446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1634674670453884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39087298456566055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0589070916338117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6118329174433805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.796628854680093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5856574042142462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9801853052999022, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.060393297599685425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.162741918086101, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.379935792649971, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1105030472756037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7720227421285821, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882098185702633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8324656261026306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5270283421831328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.06217546555423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6453990375223515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9278082837216975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7455045146044625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24549189950768446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8776276922191306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5824276372431563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5768609485289056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7464468040045025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2164448876578555, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5330633506118937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5007039944814382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.060393297599685425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.792151835919836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3779764143461617, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1105030472756037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3890413423807635, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882098185702633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01485004449327243, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.737537703976874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.06217546555423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17102554953948518, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7172783397444276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7455045146044625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6294424032211255, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7174267612273928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39087298456566055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0589070916338117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7464468040045025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.825763847390291, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5856574042142462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2722601449834858, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.060393297599685425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.43580180539183, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3366628699640999, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.857182495498916, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3890413423807635, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882098185702633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8324656261026306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5270283421831328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32753258090280846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6453990375223515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9278082837216975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7455045146044625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24549189950768446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8776276922191306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38634448950629807, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0282496373778576, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.027941716241839, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.796628854680093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5330633506118937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5007039944814382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5017340513940063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.162741918086101, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3779764143461617, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1105030472756037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.445070989651519, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882098185702633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8324656261026306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5270283421831328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.06217546555423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3584328544805033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9278082837216975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7455045146044625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24549189950768446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8776276922191306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5824276372431563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0589070916338117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.694689450460772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1135267380805072, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5330633506118937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4358333382940658, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.060393297599685425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.162741918086101, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3779764143461617, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1105030472756037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3890413423807635, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882098185702633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7964307312853464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0578149157515804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.06217546555423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8248231235575286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6998033526404125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7455045146044625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24549189950768446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8776276922191306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39087298456566055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0589070916338117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7464468040045025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.796628854680093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5856574042142462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.894431391548777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.060393297599685425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.162741918086101, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3366628699640999, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9620599221327372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3890413423807635, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882098185702633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.741359931530719, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9705083863756434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2373415417426474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6453990375223515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.752854069322331, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7455045146044625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24549189950768446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7697556164421304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5824276372431563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0589070916338117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9993064433645377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.796628854680093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5856574042142462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0500341634354378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.060393297599685425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.162741918086101, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3779764143461617, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1105030472756037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5387436054324035, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882098185702633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8324656261026306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.737537703976874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.06217546555423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6453990375223515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9278082837216975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7455045146044625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24549189950768446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8776276922191306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.308639481351741, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0589070916338117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7464468040045025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06512883561400251, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5330633506118937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5007039944814382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05179497084744543, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.162741918086101, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3779764143461617, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1105030472756037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3890413423807635, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882098185702633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8324656261026306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5270283421831328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8745829869915682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6453990375223515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9278082837216975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012300564997102859, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24549189950768446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319506776356687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08041605464597634, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0589070916338117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7464468040045025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7701614202226814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.168029327742281, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5007039944814382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.060393297599685425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.162741918086101, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3779764143461617, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.015839570821816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3890413423807635, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882098185702633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8324656261026306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.737537703976874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.06217546555423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6453990375223515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9278082837216975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.082611301419785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15532027726042152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0670054176856516, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5824276372431563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0589070916338117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7464468040045025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.796628854680093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5330633506118937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5007039944814382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.060393297599685425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.162741918086101, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3779764143461617, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6522109259879558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.54865112054067, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882098185702633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6142753686417004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5270283421831328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.06217546555423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9193649921949749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9278082837216975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7455045146044625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24549189950768446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8776276922191306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5824276372431563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0589070916338117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7464468040045025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.873425007410075, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5330633506118937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5007039944814382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16194502035804154, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.162741918086101, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3779764143461617, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1105030472756037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3890413423807635, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882098185702633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8324656261026306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5123611339898921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.06217546555423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6453990375223515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9278082837216975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7455045146044625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5058102028138174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8776276922191306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5824276372431563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0589070916338117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7464468040045025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.796628854680093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5330633506118937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5007039944814382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12760793167644707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.162741918086101, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3779764143461617, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9938408069756981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3890413423807635, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1985400752612416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7769922613325186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4910187754450663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2514514497723175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8757174538985222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7502744179596315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1790680163376087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3514153427032073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.594659435930959, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.518154467884722, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8611520284785326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18330657262132988, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8020247246281818, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.829882710556579, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9448698036820242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6160231389992737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9806000270290993, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19954264689030543, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.41378628601682943, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17722587444678706, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1985400752612416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12038967995574329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0181060078824213, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.00994190496535216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8757174538985222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.004768483409263585, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.40938590166718536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0053236336734868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5498937500246326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2815199238698298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2273567611567493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21189188879614296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9897481579944707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.829882710556579, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3269562233029587, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6160231389992737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.365937141127925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19954264689030543, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.646072867675342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6920156115206011, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4467630000736729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06761477031608132, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4910187754450663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8067637574405203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3287037501940817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7502744179596315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7332018461517829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3514153427032073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.594659435930959, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2815199238698298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8611520284785326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18330657262132988, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9897481579944707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.149037371078617, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3269562233029587, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6160231389992737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6302327461884785, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19954264689030543, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.41378628601682943, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17722587444678706, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1985400752612416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7769922613325186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4910187754450663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2514514497723175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8757174538985222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7502744179596315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1790680163376087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44483517035250075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26151645197995, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.861773075801973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.275581288175778, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.207539205716538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6526182899792585, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2233842411560842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9448698036820242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6160231389992737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.378064705727917, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19954264689030543, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2651636949046463, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13231311652099625, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4467630000736729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.352449854808474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4910187754450663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2514514497723175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8757174538985222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.136417136823739, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4631530263237698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.017783279585255, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2889330908920278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8525140613923727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8611520284785326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21189188879614296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8020247246281818, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.829882710556579, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3269562233029587, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6160231389992737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.772219992676101, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19954264689030543, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.41378628601682943, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17722587444678706, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7044969942503957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7769922613325186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4910187754450663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.00994190496535216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8757174538985222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7502744179596315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1790680163376087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3514153427032073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26151645197995, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.518154467884722, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8611520284785326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4959817267852547, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8020247246281818, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2233842411560842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9448698036820242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6160231389992737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9806000270290993, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19954264689030543, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.41378628601682943, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17722587444678706, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1985400752612416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7769922613325186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4910187754450663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2514514497723175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8757174538985222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.567881450332127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4709030659875001, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3514153427032073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.958520287254189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.518154467884722, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8611520284785326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.28003257374280416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8020247246281818, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2233842411560842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3269562233029587, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6160231389992737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6864605790421452, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19954264689030543, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.41378628601682943, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17722587444678706, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5694640387747498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1730703955413566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27133336220550563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6873222059660047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3680695739264443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0011829266890715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1310688341231607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35663893522784534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8776276922191306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6988536979085351, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5496086910275386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23972431056231525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6971024038323648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6708742215712675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17054998340301353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6829349157321465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03858272244647876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5602007399839899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1105030472756037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5433258574177643, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4369000676838146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1410189580685588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4807896955898898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1875515412438045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3680695739264443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24018159706699604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5935792995914113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0331747999426244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23435955730619784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04049505945439846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08187740898517926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23972431056231525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42871035567812316, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8180577408050449, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3193569457651422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8131194476895114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0869534588499768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24617360550779194, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8628724038144455, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7750685653796272, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.085396301339671, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1348998235821894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27133336220550563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6873222059660047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35951778766504167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0011829266890715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1310688341231607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35663893522784534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8776276922191306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5567946869533646, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5496086910275386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23972431056231525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6971024038323648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6708742215712675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08219581007255239, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6829349157321465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03858272244647876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.947624804088821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1105030472756037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0942827756391787, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1068078745570937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10706766451237598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1577774664933056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.104847920458644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.884082535978747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5636114496626559, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5935792995914113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0331747999426244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10689816294415949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6805373464218765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.569434137525913, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23972431056231525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6971024038323648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5544819027175529, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1744489216634624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8131194476895114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16687858617004164, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5486031417621362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.005490584451726677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0678163461693189, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1068078745570937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17555020326309512, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1577774664933056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6202166280343882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3680695739264443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0011829266890715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7383188868625665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35663893522784534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8776276922191306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6805373464218765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7770369340931627, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23972431056231525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6971024038323648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6708742215712675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17054998340301353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8131194476895114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.062108215784620446, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6315706851643909, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1105030472756037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5433258574177643, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1068078745570937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10706766451237598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1577774664933056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.019053538875476006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6238505630554895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.318291484843649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.023919038350223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2861515184241298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23435955730619784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8143148973089815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1910883100210736, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23972431056231525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6971024038323648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3705714025773668, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1744489216634624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8131194476895114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2835861816227877, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36563682560242605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6849544386190213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8889896775241437, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5694640387747498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1730703955413566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27133336220550563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5192131554673893, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3680695739264443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0011829266890715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5935792995914113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0331747999426244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23435955730619784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04049505945439846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5496086910275386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23972431056231525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4879768210059381, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8500760075643401, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3193569457651422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6829349157321465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03858272244647876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5602007399839899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1105030472756037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5433258574177643, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1068078745570937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5381872020298664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1577774664933056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.104847920458644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.884082535978747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.318291484843649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5935792995914113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0331747999426244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23435955730619784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6805373464218765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.569434137525913, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23972431056231525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6971024038323648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5544819027175529, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1744489216634624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8131194476895114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15802180972707364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36563682560242605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6849544386190213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5332355484406337, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1068078745570937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10706766451237598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1577774664933056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6873222059660047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3680695739264443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.318291484843649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1310688341231607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0331747999426244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.045194927571265975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6988536979085351, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5496086910275386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37299815029394606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6071593380185757, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0642806744925166, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17054998340301353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6829349157321465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6670254954912491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36563682560242605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8856351526917456, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.075946804286328, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1068078745570937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2385576755472938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1577774664933056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.942113477154002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.884082535978747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.318291484843649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5935792995914113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0331747999426244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47353066212142686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6805373464218765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6605017022908235, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8597322994132979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6971024038323648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5544819027175529, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1744489216634624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2960525489906518, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18473862989923417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36563682560242605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19651952251990534, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0398062987724341, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6220556496488097, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1410189580685588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5574902930964258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4514534847359646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5198997426996792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4663070080250946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5935792995914113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4378634820102267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4474389486574235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04049505945439846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3670219461990452, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23972431056231525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.36651017669579794, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5544819027175529, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1885522310621974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4648366462762811, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2869256118266337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24855597204335605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6849544386190213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8748987287612982, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5694640387747498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0341525243292014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5574902930964258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2970788429798639, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19755979459974093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.318291484843649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7275049672478179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6781357291256151, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8776276922191306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04049505945439846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5244609315254407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.048968222393817706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42871035567812316, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6708742215712675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17054998340301353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8131194476895114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0869534588499768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5602007399839899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6909279275172324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5433258574177643, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6220556496488097, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1410189580685588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5574902930964258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5192131554673893, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3680695739264443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5957626082942027, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5935792995914113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0331747999426244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23435955730619784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04049505945439846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5244609315254407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23972431056231525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42871035567812316, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5544819027175529, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3193569457651422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3141150918649568, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0869534588499768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.03691535424130543, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6849544386190213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7750685653796272, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6220556496488097, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1410189580685588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5574902930964258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5192131554673893, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2400657731031823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.318291484843649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5935792995914113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41209749966780296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23435955730619784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5925296357900951, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5244609315254407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23972431056231525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42871035567812316, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5544819027175529, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3193569457651422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5423263589088527, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.694527726987795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6271943353829298, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6849544386190213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7750685653796272, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5694640387747498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6623829795527143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27133336220550563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6873222059660047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3680695739264443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0011829266890715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1310688341231607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6986029915153471, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2623487918344263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6988536979085351, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.779619219305812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3142824877967537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.100249832444735, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6708742215712675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17054998340301353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6829349157321465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03858272244647876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5602007399839899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1105030472756037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5433258574177643, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5910966007989262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07506132600092952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2602441017421049, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.804082947364014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9381032187240154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7488646664429071, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.763461620206067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9709129102327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4902142746693455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9478203071713769, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11514391386007722, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8743626878947723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42002032383265764, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6708742215712675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4824347110033522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.182123233350652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.593027100018237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6412592766886563, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5114574005560781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13081366697311392, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7410496978944984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07506132600092952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22062193120035611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.121167880933408, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9381032187240154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7488646664429071, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.763461620206067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9709129102327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4902142746693455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5824975017077861, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11514391386007722, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8743626878947723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4227642135982459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9888892293130718, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4824347110033522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.182123233350652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.050960666870398, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1576327854692947, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5114574005560781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13081366697311392, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7936402357839747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1346431647364077, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6695987376809402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9368390050376256, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.010849619185827108, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.378107121602617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5604435584089131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064113522111043, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4902142746693455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009039179149825105, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3182632858785812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34020634875210376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5881393950549121, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6708742215712675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7017446611692277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4450597006136177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.950762202740369, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2983062258817868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.471418036363637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17920589165831374, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5910966007989262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.48786870874815086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8585560427564661, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.804082947364014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9381032187240154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33863214592335894, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.763461620206067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9709129102327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4902142746693455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.029626120737643147, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11514391386007722, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8743626878947723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42002032383265764, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6708742215712675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4824347110033522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.182123233350652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.395304179167375, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6412592766886563, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5114574005560781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13081366697311392, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7234960886764177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07506132600092952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2602441017421049, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.804082947364014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9381032187240154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7488646664429071, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.763461620206067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6475799611516053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4902142746693455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9478203071713769, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8297257450102329, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8743626878947723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42002032383265764, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8579623379785188, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5978397705366479, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.182123233350652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.593027100018237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7189256237451646, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5114574005560781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5982223804680031, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0439277343838609, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22460426415875467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8178223839260554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.406808294034249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42529332695755884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.378107121602617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3227276205901286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064113522111043, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4902142746693455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009039179149825105, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3048386129650142, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34020634875210376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5881393950549121, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6708742215712675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7017446611692277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4450597006136177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.950762202740369, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.983952023329109, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.471418036363637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13081366697311392, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5910966007989262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48609022873508423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17120819048226357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.406808294034249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16813180286531837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.378107121602617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3227276205901286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3274554181832898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4902142746693455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1938980650693738, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.16599558823893878, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8743626878947723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5881393950549121, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6708742215712675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8548422899294175, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.182123233350652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.950762202740369, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6412592766886563, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5114574005560781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13081366697311392, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7936402357839747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22460426415875467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2602441017421049, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.406808294034249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17076094219565294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3767030069270563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3227276205901286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5257223247146627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0640562942216887, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009039179149825105, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.16599558823893878, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34020634875210376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5881393950549121, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6708742215712675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7017446611692277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4450597006136177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.950762202740369, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2983062258817868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.471418036363637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13081366697311392, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5910966007989262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.47284674652585823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2602441017421049, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.406808294034249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3776684648977625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8568095957821638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5668982377663205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064113522111043, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4902142746693455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009039179149825105, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.16599558823893878, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7239885625493401, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5881393950549121, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6708742215712675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4824347110033522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4450597006136177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.986050634449396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2983062258817868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.471418036363637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4052596997270881, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5910966007989262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07506132600092952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.38055575331622804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.804082947364014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8674759257085236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7488646664429071, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.763461620206067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1712968242391235, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4902142746693455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9478203071713769, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11514391386007722, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8743626878947723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42002032383265764, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6708742215712675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4824347110033522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.182123233350652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.593027100018237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6412592766886563, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5114574005560781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3433264345549731, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7936402357839747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22460426415875467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2602441017421049, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.284558205640611, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3776684648977625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.894497658440764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3227276205901286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064113522111043, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0860109197291368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009039179149825105, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5246647397826912, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34020634875210376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5881393950549121, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6708742215712675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7017446611692277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2563750229019535, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.950762202740369, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17912168340183676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6127585191882269, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09403831080108438, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1068078745570937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1410189580685588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0689800722296243, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0163645877853122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3680695739264443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2493706735303618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5935792995914113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0331747999426244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23435955730619784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04049505945439846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5244609315254407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23972431056231525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6971024038323648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7228681167601385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1744489216634624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8131194476895114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.356236770753444, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.013455577468172625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6849544386190213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5106749841517566, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.188387644089234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2343424231767468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9041001094806553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.406808294034249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8547202935132638, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8603285100655882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49161044988039904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064113522111043, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4902142746693455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009039179149825105, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7933377574603893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.040801234343288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6210499932407485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6708742215712675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5187436850689686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7157151743502628, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.162741918086101, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5315739112186705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.471418036363637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.44734524974430023, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9283947576114902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.016274653850522153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13517707629811526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.591438015726128, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7222961229083535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5414978273544457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.953434137030325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14241831907492053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8512821070848224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6591322705024523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1733239902069927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8196085625860638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05953319405677093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6033995129678796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8969769422523681, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.890123821849288, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6535580235821727, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1927202073926568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7397384715822377, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.44734524974430023, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.372887681250188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22190927733530197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6087920485765208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.591438015726128, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7222961229083535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8103953513282758, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.953434137030325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.283344385926235, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23435955730619784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04049505945439846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7933377574603893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9302885275979211, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05953319405677093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10094552398708978, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5187436850689686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8805271601425777, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.564989249894503, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.35266343257966776, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7397384715822377, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.44734524974430023, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.188387644089234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6338142677770789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.484349191047754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9807232683237173, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7609848239846695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9640497449379597, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4257631659875676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0331747999426244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23435955730619784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36782833596460984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5244609315254407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0487383454701311, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1941664223669632, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7228681167601385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1744489216634624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7157151743502628, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.356236770753444, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5315739112186705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.471418036363637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5106749841517566, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5370261555010527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.001749838205389459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0689800722296243, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0163645877853122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3680695739264443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2493706735303618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5935792995914113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0331747999426244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23435955730619784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04049505945439846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6953657391922357, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23972431056231525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2735938182335587, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7228681167601385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0892285102354733, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8131194476895114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7648855300989768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5725157749504968, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8812729795258121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5106749841517566, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.372887681250188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.016274653850522153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5775846678124539, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.591438015726128, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7222961229083535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5433205168681463, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.953434137030325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4362973189367675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23435955730619784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04049505945439846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7933377574603893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3928069292013032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18935905140529488, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34878528704287715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5077786708700378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8805271601425777, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.564989249894503, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5315739112186705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0008580672874046735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.44734524974430023, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6331802008860825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5949355738026639, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0689800722296243, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0163645877853122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3680695739264443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0170399406765285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5935792995914113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0331747999426244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23435955730619784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04049505945439846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5244609315254407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23972431056231525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6971024038323648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7228681167601385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6290529498266609, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.28079329635021544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7777804753121247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.013455577468172625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0694501026018783, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5106749841517566, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9283947576114902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03418080877410268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6669476910799876, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0438449405194605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7222961229083535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4942155385880516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11393228228902941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14241831907492053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3374550795873064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6591322705024523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5668425185084254, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8196085625860638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7677200876172938, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.645698032280344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6368543619885787, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6785502499153121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.162741918086101, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1927202073926568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6849544386190213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5938018078181175, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2422526396110622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7653775985360415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0689800722296243, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0163645877853122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3680695739264443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8603285100655882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49161044988039904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0331747999426244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7074920813621358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009039179149825105, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.614328603246985, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23972431056231525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6069812087052662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7228681167601385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9763466808262677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7157151743502628, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.162741918086101, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.013455577468172625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5956952946752628, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5106749841517566, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5900934520917303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6339945963451008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.728568227973899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7875737769835056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.138320917302649, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0533264285852773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.087910483233875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6564610107387017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.119509093657599, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.221464218357444, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8602861741539211, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.25600117756504376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3991544069228543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1602182829479555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4474538585838608, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4541188551905229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0172223919256513, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.404514580888752, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06726525587782073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1005503062269093, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3486281131860547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5432522968904363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9675342658271673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.651393129442505, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9099822755403587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1694849346479197, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3179322218865057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6564610107387017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6224877344293246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4508585144592585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5226299375119621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.25600117756504376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3991544069228543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9149402770390147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.611763127508974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11949936769253344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.073337907176291, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8897228871208642, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3967930336953414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.231990730960993, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3486281131860547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2682273504828898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17904494315115393, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.621455078468534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9099822755403587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5365114508209583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2194649806891347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6564610107387017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4869078741358566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4508585144592585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5226299375119621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.25600117756504376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3991544069228543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.38672720234996, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.845927844182909, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11949936769253344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6533128180176533, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.64771955984198, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8451212762805703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1005503062269093, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3691539379998371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.736266226417069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9675342658271673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2142098349941166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6659158306975642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1694849346479197, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1140890987553491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6564610107387017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6224877344293246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4508585144592585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8384696324564342, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6259615278623782, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.833188900651823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.070708105453077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.528962712870046, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22084172673137392, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9330771018821737, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8897228871208642, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6343561948328829, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0020901574883798, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5900934520917303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6339945963451008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.728568227973899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7875737769835056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9099822755403587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0533264285852773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2194649806891347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6564610107387017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.119509093657599, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4508585144592585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5226299375119621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.25600117756504376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3407185698066244, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.744471196892297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4719210093654256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11949936769253344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0172223919256513, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6105552083703931, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06726525587782073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1005503062269093, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6370157124206681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6339945963451008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9675342658271673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.651393129442505, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6659158306975642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1694849346479197, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0871973604108482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6564610107387017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6611492603466892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.221464218357444, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2817538220725455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0543754503234377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.763329107854011, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8068588538355177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8194377538449085, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.43322850374383526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9330771018821737, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.404514580888752, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06726525587782073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.645872412269392, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2862149145431805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6339945963451008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.728568227973899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7875737769835056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.138320917302649, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2975051406819804, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.087910483233875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6564610107387017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5272716908164545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9991078892490624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8602861741539211, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.25600117756504376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3991544069228543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7741036202683708, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4474538585838608, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4541188551905229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0172223919256513, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.404514580888752, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06726525587782073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1005503062269093, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.007850475823428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5432522968904363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9675342658271673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.621455078468534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8652507410379272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2469514275999023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0392512264265448, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0216127497024283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6224877344293246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4508585144592585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5226299375119621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6259615278623782, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.833188900651823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.070708105453077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.528962712870046, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7812309586356643, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2901442186656213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8897228871208642, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.451761505838225, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2331289478792893, enabled: true}
species:
  - id: 8
    best_fitness: 10
    last_improved: 23
    created: 10
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9909
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5900934520917303, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.09554951652694021, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.25568094086893994, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7875737769835056, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6172140821045622, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.6254157657625394, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6102373516296412, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.275069457325355, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4869078741358566, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.4508585144592585, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5226299375119621, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.011021868688065262, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.3991544069228543, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1602182829479555, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.611763127508974, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.42854615983300826, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.9330771018821737, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.242318940075982, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.20590079295127117, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.697717318155094, enabled: true}
  - id: 115
    best_fitness: 10
    last_improved: 87
    created: 68
    members: [10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035]
    representative:
      id: 9929
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5061967842698656, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.530677496364324, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6990214415858098, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.1178600139934254, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2978931768299455, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4792766581022366, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4810404135004887, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.5347184256221447, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9262911268012577, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.35971645921446443, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7827957685944565, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.7879381093646067, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.2395799360423463, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1093929485210101, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6270192414386035, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.4323059233376307, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.581213227162858, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.110488849975983, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6769504241069657, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5931384271300653, enabled: true}
  - id: 131
    best_fitness: 8.582006102826622
    last_improved: 95
    created: 83
    members: [10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10073, 10076]
    representative:
      id: 9936
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.5882098185702633, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8324656261026306, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.5270283421831328, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.06217546555423, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6453990375223515, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9278082837216975, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7455045146044625, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.24549189950768446, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8776276922191306, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5824276372431563, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.0589070916338117, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7464468040045025, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.796628854680093, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5330633506118937, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.5007039944814382, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.060393297599685425, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.162741918086101, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3779764143461617, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.1105030472756037, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.3890413423807635, enabled: true}
  - id: 135
    best_fitness: 8.483033559696128
    last_improved: 92
    created: 86
    members: [10049, 10050, 10051, 10052, 10053, 10054, 10055]
    representative:
      id: 9946
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.3388889438450642, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.37546003280214957, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.4910187754450663, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5542157439944577, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8757174538985222, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.7502744179596315, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.32489312756322647, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.3514153427032073, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.594659435930959, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.518154467884722, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.7537106117877708, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.18330657262132988, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.8020247246281818, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.32685999818564615, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.4003459766966948, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6160231389992737, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.5273787553034963, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.19954264689030543, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.41378628601682943, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.934927559877107, enabled: true}
  - id: 136
    best_fitness: 9.316858218560798
    last_improved: 90
    created: 88
    members: [10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10078, 10081, 10082, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091]
    representative:
      id: 9960
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1068078745570937, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.06175411605866056, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5574902930964258, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.104847920458644, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3680695739264443, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.318291484843649, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.5935792995914113, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.12170910785828792, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0499983425416577, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.04049505945439846, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.5244609315254407, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5307366819118733, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6971024038323648, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5544819027175529, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.1744489216634624, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8131194476895114, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.22321341022585175, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.03691535424130543, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.24184475836401226, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.075946804286328, enabled: true}
  - id: 142
    best_fitness: 7.990337364762628
    last_improved: 98
    created: 91
    members: [10071, 10072, 10074, 10075, 10077, 10079, 10080]
    representative:
      id: 9972
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5910966007989262, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.07506132600092952, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.2602441017421049, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.804082947364014, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9381032187240154, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7488646664429071, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.763461620206067, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9709129102327, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.4902142746693455, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9478203071713769, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.11514391386007722, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.8743626878947723, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.42002032383265764, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6708742215712675, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.4824347110033522, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.182123233350652, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.593027100018237, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6412592766886563, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5114574005560781, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.13081366697311392, enabled: true}
  - id: 147
    best_fitness: 7.018439830263022
    last_improved: 99
    created: 98
    members: [10083]
    representative:
      id: 9984
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.372887681250188, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.016274653850522153, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.6087920485765208, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.591438015726128, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7222961229083535, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.8103953513282758, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.953434137030325, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7353388493717296, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.23435955730619784, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.04049505945439846, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.7933377574603893, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.3928069292013032, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.05953319405677093, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.34878528704287715, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.5187436850689686, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.8805271601425777, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.564989249894503, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5315739112186705, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7397384715822377, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.44734524974430023, enabled: true}
champion:
  fitness: 10
  generation: 17
  genome:
    id: 1754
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.846186331214208, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0730633522621835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40851619634890957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.057239471284966204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06033400831725355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21047678612631415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4110521595427956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1322473487369438, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19294814141538952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4578965564700767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11761072981902056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11733251805268727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32282417088168125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1780159906171783, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.004656576694715697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10118708553486333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4016914212489613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1143663088893616, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7783334454143686, enabled: true}
history:
  - [0, 0.5681055740212146, 0.0058666630391312835, 0.056516435331538696, 0, 10, 4, 6, 20, 0]
  - [1, 0.9199234352114717, 0.07883042366432724, 0.20924124247321235, 0, 196, 3, 6, 20, 0]
  - [2, 7.972530799629291, 0.25083231449829435, 0.9555136051687303, 0, 201, 1, 6, 20, 0]
  - [3, 7.972530799629291, 0.22897108930277688, 0.8509240805751837, 0, 300, 1, 6, 20, 0]
  - [4, 7.972530799629291, 0.4098103884572473, 1.198308879322383, 0, 400, 2, 6, 20, 0]
  - [5, 7.972530799629291, 0.5128333806997272, 1.3559604575659736, 0, 500, 3, 6, 20, 0]
  - [6, 8.595841649020976, 0.49562750186455806, 1.406668113226981, 0, 628, 4, 6, 20, 0]
  - [7, 8.595841649020976, 0.8756568173612723, 1.6626806640376868, 0, 700, 3, 6, 20, 0]
  - [8, 8.595841649020976, 1.0961107276946873, 1.850212227984706, 0, 800, 3, 6, 20, 0]
  - [9, 8.595841649020976, 1.1658928341582528, 1.8149685868639502, 0, 900, 3, 6, 20, 0]
  - [10, 8.595841649020976, 1.2454132076452973, 1.9325797984069326, 0, 1000, 8, 6, 20, 0]
  - [11, 8.595841649020976, 1.7594126526726048, 2.2934265285949174, 0, 1142, 7, 6, 20, 0]
  - [12, 8.97743923758527, 1.9088458397653063, 2.464437233612513, 0, 1211, 9, 6, 20, 0]
  - [13, 8.97743923758527, 1.6328515302459146, 2.298408830697913, 0, 1300, 9, 6, 20, 0]
  - [14, 8.97743923758527, 1.6591957725472677, 2.288089273466857, 0, 1458, 10, 6, 20, 0]
  - [15, 9.986221506333186, 1.9830273394108346, 2.65590258092982, 0, 1562, 8, 6, 20, 0]
  - [16, 9.986221506333186, 2.3313004551016965, 2.66276039991877, 0, 1634, 9, 6, 20, 0]
  - [17, 10, 2.0434426763693034, 2.61659195829911, 0, 1754, 9, 6, 20, 0]
  - [18, 10, 2.289548091793786, 3.04380621438714, 0, 1827, 10, 6, 20, 0]
  - [19, 10, 1.6826521739510858, 2.5270422928843868, 0, 1926, 10, 6, 20, 0]
  - [20, 10, 1.8739425802191831, 2.689983279369606, 0, 2023, 11, 6, 20, 0]
  - [21, 10, 2.061807067358019, 2.8450814690431625, 0, 2121, 10, 6, 20, 0]
  - [22, 10, 2.067332876083929, 2.8065445214312303, 0, 2200, 8, 6, 20, 0]
  - [23, 10, 2.196136799424049, 2.7469655881289254, 0, 2319, 10, 6, 20, 0]
  - [24, 10, 2.2019869681610547, 2.992702110295169, 0, 2408, 12, 6, 20, 0]
  - [25, 10, 2.1547848368229596, 3.0424642776362494, 0, 2506, 11, 6, 20, 0]
  - [26, 10, 2.360601997426857, 3.2655756142951984, 0, 2600, 10, 6, 20, 0]
  - [27, 10, 2.2989569679032282, 3.2513263550028184, 0, 2700, 8, 6, 20, 0]
  - [28, 10, 2.722333832263723, 3.3409757224994725, 0, 2800, 8, 6, 20, 0]
  - [29, 10, 2.649260983593002, 3.3170344050866993, 0, 2900, 9, 6, 20, 0]
  - [30, 10, 2.467456881478712, 3.2332529362418203, 0, 3019, 9, 6, 20, 0]
  - [31, 10, 2.439465461717458, 3.1374430478194375, 0, 3100, 9, 6, 20, 0]
  - [32, 10, 2.0294703502725118, 3.007231889613706, 0, 3208, 9, 6, 20, 0]
  - [33, 10, 1.7057828664362185, 2.5117357747334403, 0, 3318, 7, 6, 20, 0]
  - [34, 10, 2.4735966040554827, 2.978522358891911, 0, 3421, 7, 6, 20, 0]
  - [35, 10, 2.105352706002542, 2.8223832696973292, 0, 3517, 9, 6, 20, 0]
  - [36, 10, 1.8797915641643543, 2.8410090608030396, 0, 3610, 11, 6, 20, 0]
  - [37, 10, 2.102143927597132, 2.943986299987782, 0, 3700, 9, 6, 20, 0]
  - [38, 10, 1.9191249783230344, 2.908517110340375, 0, 3800, 7, 6, 20, 0]
  - [39, 10, 2.309475258176049, 3.0605173427914294, 0, 3900, 7, 6, 20.01, 0.01]
  - [40, 10, 1.6910567996080994, 2.5514463912172043, 0, 4000, 8, 6, 20, 0]
  - [41, 10, 1.7978103985089673, 2.541096143733805, 0, 4100, 7, 6, 20, 0]
  - [42, 10, 1.960691605705857, 2.5763899146337415, 0, 4200, 7, 6, 20, 0]
  - [43, 10, 2.010217646253385, 2.7702697450941765, 0, 4300, 9, 6, 20, 0]
  - [44, 10, 1.9550053874119342, 2.7223758701185456, 0, 4400, 9, 6, 20, 0]
  - [45, 10, 2.050925143285547, 2.923535894416233, 0, 4500, 10, 6, 20, 0]
  - [46, 10, 2.4949179204037573, 2.940278561641078, 0, 4600, 11, 6, 20, 0]
  - [47, 10, 2.078049978140016, 2.957059634920517, 0, 4700, 10, 6, 20, 0]
  - [48, 10, 2.3536628741067354, 2.991384232347773, 0, 4800, 9, 6, 20, 0]
  - [49, 10, 2.325148079146372, 2.6725269457843353, 0, 4900, 9, 6, 20, 0]
  - [50, 10, 1.5665269784390694, 2.1983904082608916, 0, 5017, 8, 6, 20, 0]
  - [51, 10, 1.8571642769666388, 2.2777702018026904, 0, 5100, 7, 6, 20, 0]
  - [52, 10, 1.9475910701024695, 2.8880586365810266, 0, 5200, 10, 6, 20, 0]
  - [53, 10, 2.060476188095535, 2.734213641332591, 0, 5300, 10, 6, 20, 0]
  - [54, 10, 1.8137024309371181, 2.637383949074182, 0, 5400, 10, 6, 20, 0]
  - [55, 10, 1.9902674295771177, 2.8720434156899493, 0, 5500, 9, 6, 20, 0]
  - [56, 10, 2.4251070368077126, 3.1230888188178687, 0, 5600, 9, 6, 20, 0]
  - [57, 10, 2.6612556157805187, 3.2609997824918446, 0, 5700, 12, 6, 20, 0]
  - [58, 10, 2.21348966492222, 3.0516052447943687, 0, 5800, 11, 6, 20, 0]
  - [59, 10, 2.320639832694131, 3.280729645685914, 0, 5900, 8, 6, 20, 0]
  - [60, 10, 1.919523995200779, 2.7640419838400074, 0, 6000, 10, 6, 20, 0]
  - [61, 10, 1.9724805247909234, 2.741151802140254, 0, 6100, 13, 6, 20, 0]
  - [62, 10, 1.8943426823483216, 2.643508237067193, 0, 6200, 10, 6, 20, 0]
  - [63, 10, 2.07175680645374, 2.980046618956668, 0, 6300, 11, 6, 20, 0]
  - [64, 10, 2.1076696677537226, 2.8935577378847417, 0, 6400, 14, 6, 20, 0]
  - [65, 10, 2.1036121638538963, 2.811345202936833, 0, 6500, 12, 6, 20, 0]
  - [66, 10, 2.305367274464331, 3.0206621211604414, 0, 6600, 12, 6, 20, 0]
  - [67, 10, 2.374227282934641, 3.183472729860028, 0, 6700, 9, 6, 20, 0]
  - [68, 10, 2.160292846621216, 3.0424070712302114, 0, 6800, 9, 6, 20, 0]
  - [69, 10, 2.400798384810936, 3.2228446605023646, 0, 6900, 7, 6, 20, 0]
  - [70, 10, 2.3832902500130784, 3.1130048238685086, 0, 7000, 6, 6, 20, 0]
  - [71, 10, 1.682622970153528, 2.7070706229074624, 0, 7100, 7, 6, 20, 0]
  - [72, 10, 1.8578902811027687, 2.853306186897787, 0, 7200, 4, 6, 20, 0]
  - [73, 10, 2.303578222798839, 2.934162168797279, 0, 7300, 4, 6, 20.01, 0.01]
  - [74, 10, 1.7214752546886782, 2.4312855240601694, 0, 7400, 5, 6, 20, 0]
  - [75, 10, 1.233005066199992, 2.244145524152665, 0, 7500, 4, 6, 20, 0]
  - [76, 10, 1.8717759846057043, 2.7027499290559507, 0, 7600, 5, 6, 20, 0]
  - [77, 10, 1.4746962459541806, 2.503186650375787, 0, 7700, 7, 6, 20, 0]
  - [78, 10, 2.2649193447057656, 3.2216323255232684, 0, 7800, 6, 6, 20, 0]
  - [79, 10, 1.795897805604627, 2.8418675473807578, 0, 7900, 8, 6, 20, 0]
  - [80, 10, 1.2661560664414533, 2.3433551894993974, 0, 8000, 6, 6, 20, 0]
  - [81, 10, 1.4705075353670929, 2.4437767031959736, 0, 8100, 6, 6, 20, 0]
  - [82, 10, 1.5818305083760122, 2.4340141034151315, 0, 8200, 6, 6, 20, 0]
  - [83, 10, 1.1489351170935405, 2.2630639916641253, 0, 8300, 7, 6, 20, 0]
  - [84, 10, 1.9638618476028842, 2.7385408011663315, 0, 8400, 6, 6, 20, 0]
  - [85, 10, 2.0243318657931506, 2.9991922914379687, 0, 8500, 7, 6, 20.01, 0.01]
  - [86, 10, 1.4936336661789467, 2.2869617252841903, 0, 8600, 8, 6, 20, 0]
  - [87, 10, 1.8461003373584064, 2.834547932433294, 0, 8700, 6, 6, 20, 0]
  - [88, 10, 1.7912702272359484, 2.4562634438480377, 0, 8800, 7, 6, 20, 0]
  - [89, 10, 1.4693592251029406, 2.3981590206845356, 0, 8900, 9, 6, 20, 0]
  - [90, 10, 1.6445964861160476, 2.5406793601253286, 0, 9000, 8, 6, 20, 0]
  - [91, 10, 1.9236949544865087, 2.7061454643284755, 0, 9100, 8, 6, 20.01, 0.01]
  - [92, 10, 1.9831349136796539, 2.9856895369153, 0, 9200, 7, 6, 20, 0]
  - [93, 10, 2.0750241196101893, 2.8563139528171577, 0, 9300, 8, 6, 20, 0]
  - [94, 10, 2.242010868584484, 2.878919123426205, 0, 9400, 8, 6, 20, 0]
  - [95, 10, 2.099362712473566, 2.651998295577278, 0, 9500, 9, 6, 20, 0]
  - [96, 10, 1.9912025854513675, 2.7345932980164482, 0, 9600, 9, 6, 20, 0]
  - [97, 10, 1.644073284914259, 2.6135964689783977, 0, 9700, 9, 6, 20, 0]
  - [98, 10, 1.9790650997075343, 2.76433329243086, 0, 9800, 8, 6, 20, 0]
  - [99, 10, 1.784251589591925, 2.5298116237423933, 0, 9900, 10, 6, 20, 0]
# checksum d97b4e5640f304c2
