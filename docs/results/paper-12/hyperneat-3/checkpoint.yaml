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

rng: 14369094737397960411 8064852350060456870 18273666724600107836 6966983474676212300 17466388861767003026 3198195381339538417 7910473541111648453 16964950661259931619 5161485126280658362 6158771143217331749 7024439992662691586 1196413383768534272 18269224424269589718 5833984713821436012 9388463347577946704 1015071510290364660 271776653488000421 10644043977634109850 2609267937420305541 8835202232001937603 5210616907349644859 10281880452509500103 2674559794973665990 351774891517290282 2886659483063634374 18224254185972435541 4085734929744034203 17562884190891956852 1161719954370171021 8102802443412420535 6363529961573987485 12222465405079230618 1552826826929829895 17615888850776733223 2514629957953827738 1384366246342175920 8914276128012964312 2074142509400316822 16546652865563776432 6268167803772464106 5365025717328330707 8858074174677495092 13004992041034449255 1178631046987898354 15567187175771244474 7458058520443180321 2616718468670286522 5380729667937241829 8732658454526410647 3056429018508663167 4328992367334244970 729691995681011098 12452316288070348886 3132234632255211827 1998946304374043763 12317564815719508810 16820922969896467529 6598208888819422417 14021243795359837808 4042251046394581231 16477108642291354035 8130311071911270610 10911100296272807119 6275722545382926721 2992080784497091095 5745538437983125565 11112834112750347735 6555751167468075556 2882626261007513942 5915635036069239615 9204743127432884976 16752810176783527221 7971797653209125889 8858376064109211454 6519178050370252074 3067668303530260454 2856902509391616221 6318958777445832279 8864832949943331557 5597032329183769024 10130087856206396665 9570245711757961154 9219316906146051408 4439988437098097932 5561173673226080000 6128273674020862096 10252813230182007673 3495842578340217171 9098844670476413566 13110265421758541531 10878101208398520009 1604572052545959692 16224758444093211979 3350100473436039182 15925795597699953208 7208764535291669701 7594042520563681820 5857953373074370803 6139628406560318938 5152267502175569486 434461341926426604 15616000303060031556 13207303211724301806 7429480170725366517 18107720778711999389 1414378203803124778 11996637372983087841 10961946338088612838 6660264813929766376 6875607037853567024 10562448129963874652 18246843282026717487 7437702533608633381 10790625718234250101 267991633627890824 16981308962747128220 4872059493072910342 946012361720871309 4918345469519837825 2663126981843875297 16348429903617589085 7515933929081553493 1465409677681596421 8463066255636416653 7181984713749919093 1174489438551206474 16047092761032134923 13023369770217480593 1094509305116786726 5145479708099159470 12529868755206348785 5636204846587001540 9559366651783717539 10565208820236415037 4614821176479973809 14358113760846718607 14067896939120207762 8099382286268445684 17511002140958229008 8752760572606320972 4703963341723023431 3946495857466320575 6904168584134524051 2708362946246721520 11667194052251646719 2025262221984468312 13226198866237918479 17812488511065294947 9652284822845222658 5202391172309905455 7798725350606032815 11591185787434433764 3920701162192182942 5492996783498318826 17988311293621898164 7950177916102903342 14569046431005770397 14840585267412188336 16158706823501571747 2522483957560939773 13762544188545023065 2060455674262721142 431631360519904985 10761200777179944002 12794691387468677188 9271613412916570044 15668801234751126974 7058041132454192334 16911123157801604328 14627426179648275016 5737254939400659325 14510127069047468214 3563844425829529714 15354906547364567746 1270608851556265230 8811139187483262655 1268973319398961247 17676134845183745920 604269207077234177 5753982219284236873 7529019502938972792 11082574701219738023 11499796371749592425 14520920898278126322 16757198246478929501 9191046432876908939 2903552286803996752 5397718856472078764 12983192445618995303 14320313803079424610 4030891709856297224 17931944864607398176 17880372975793047850 4491621656810588132 9807574119382047685 12656388472400223991 15451277397528406913 1830825670766382381 11772018055564996943 11960160529020564401 14127609556804985697 3772434941060255988 5396461600073347981 7986537902513610644 10991708055152129720 7860721309492941095 1022168645912356586 14982484513886753695 12243362849252966853 2616104687145468349 4810270154901386405 1400533560281433268 8411651607836474482 5040050578861243644 7371862380678202627 6238059962815736784 17649179482434433357 4712978013540990968 12791457338178824264 7778999317970987746 8370811502640403548 3913997232210626991 766870692893010593 17793690701756810302 4946812253892990872 14961509918754577167 1415580682417349647 10622245919161611271 3245180109586768582 16131370330839329936 2696757955317402972 7882872575810667640 3685425531456227095 5530157054203910307 8915140123549449953 17743794160048540033 15740699977987909071 13959983719517044135 10113900444577932133 13630253166926477681 6858643246139086478 270046139384190695 1075402637869984145 914122505412631796 630279898039134161 8825702720102333811 8975567877372976617 10895549319950568786 5298734507088225460 16493569553791966091 9569580769996183420 15512960874438621637 6141848856796466239 10056985793882707118 9378406458678624783 3401090629327278693 333454794474442041 15621764494116654782 7841271290515649432 10134667518521030392 16709082864627006238 5478191821647576923 6145313047215749175 11915476547545023666 3804577461547319874 158756224028667897 16651181063624392540 7736038671280899602 15692695162577421248 12063649660941468190 17588531214246717904 5033925337432094543 17179678425858862835 15232673107304080697 900522790505474071 2270493351890434715 4764922484622709424 10603581750907582007 3984179635074487804 7018777693630758060 659855842589491266 17932592862469425383 11176485055723182782 4340850009125200369 1894099290000775431 4772106075249012019 1064520228571870892 560794882813405681 9441583672675156083 528963474970214420 7579023356536452927 723842526225757120 12026298545830585939 7658333668582350502 14665049847195273756 10641865173096965452 3001763771647816136 12852946890637082847 9231647740524885666 13905901033640674002 13595716127678278488 3426016859107181063 6270630139990785779 13375451298900225214 3044883853654292050 11044921572498238587 114746559538209194 17492939152820437405 13036038711206413802 9777192380257645743 10406930348456073107 13425492165448644778 54
next_genome_id: 10100
next_species_id: 25
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [1, 11, 18], [2, 5, 2], [2, 6, 7], [2, 7, 10], [2, 10, 16], [3, 5, 3], [3, 6, 8], [3, 12, 20], [4, 5, 4], [4, 6, 9], [4, 8, 12], [4, 9, 14], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [11, 5, 19], [12, 6, 21]]
  splits: [[1, 5, 11], [2, 5, 10], [2, 6, 7], [3, 6, 12], [4, 5, 9], [4, 6, 8]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14557901537476464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2754244739652085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6382036294872055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0941650413723105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3820734080414266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4360267405680078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6871269819893806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22639110162650478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43636556644024105, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2721519601905322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2759657279463563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0705205187083533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0718451773739515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0941650413723105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3820734080414266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4360267405680078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3480050021295042, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20564529200171627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25743562274531073, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14557901537476464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2140861232109, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7665115341672557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0941650413723105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36833151011256704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4360267405680078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6871269819893806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21591622317815806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43636556644024105, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14557901537476464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9945784499071633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6563648135139722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9685585182063343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0941650413723105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.004085886798676608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22302643288979632, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6871269819893806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0292113764938229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43636556644024105, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47718189220306984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2754244739652085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10309129827644126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8266815604050755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4283817590285697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4146338919527948, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8764006760734437, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6871269819893806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5858808784804632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43636556644024105, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24954708188187283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3996393959136078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.33383877975801, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40118164296724196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9274503947212784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.942641713773849, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22302643288979632, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4757564735314577, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8467220839104392, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43636556644024105, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.02588428145696775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.267537168088759, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4731975904342719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.40425125753476265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4146338919527948, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.310836953555798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4754001027107879, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20564529200171627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0234940762183937, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0476598837959674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1486488860738246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6382036294872055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0941650413723105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3820734080414266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2591963542574645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5090678273827587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22639110162650478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.046639437010367046, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2721519601905322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2754244739652085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0705205187083533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6089046705330365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6297014674824848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3820734080414266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3562024432760227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4766809859269454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22639110162650478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.010259338855517691, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8030280074598544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9151094306170768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6382036294872055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0941650413723105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4799409512702688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9724770544043264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1044891326342894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.547265648907054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43636556644024105, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05098429666267283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1486488860738246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9390147488527747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0941650413723105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5410493926742952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4360267405680078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4729305735922424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22639110162650478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.046639437010367046, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24954708188187283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.082786755564267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4731975904342719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8675028405821539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0941650413723105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5615928773897916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4360267405680078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1863891200843333, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07435890263413289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6030141522444057, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24954708188187283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.522079307528536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1621383285825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6568202375801879, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4146338919527948, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4982445709400649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33643847825572226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41944126981550517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.590337099969425, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.02588428145696775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2759657279463563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24962817602315202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5021916280397911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9397194132967949, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.310836953555798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5188704170917038, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.471835829689305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4473081443767925, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2515329121475815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.141836563754396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6868585830894194, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07779486249818612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2998982193678703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5410493926742952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4360267405680078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6871269819893806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22639110162650478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0654710549911095, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7911710035639383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2754244739652085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6382036294872055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2369928927199636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9576785710659852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5161096374572538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1863891200843333, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05672617645825484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43636556644024105, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24954708188187283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.082786755564267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4731975904342719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4283817590285697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4146338919527948, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8764006760734437, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6100670077779713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3212437619281797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.895758348089701, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5812681249485263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.323652911989767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1342069089425753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7923157048475724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.011356335664804762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4859037447722234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2346702399100917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6871269819893806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41944126981550517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43636556644024105, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21490206208256854, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.075200941158041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0677022261274773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.475927763087268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5591478042642226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2346702399100917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6871269819893806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41944126981550517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.895758348089701, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24954708188187283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3791827490749158, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0677022261274773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3053878365345821, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4799409512702688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2346702399100917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6871269819893806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4032581819206734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2721595584331902, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24954708188187283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2759657279463563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.33383877975801, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4475928298904313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4283817590285697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3211807736097065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8764006760734437, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7606589714507624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41944126981550517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22201466311290824, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14557901537476464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2754244739652085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6382036294872055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0941650413723105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3820734080414266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4360267405680078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6871269819893806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42769388139973674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43636556644024105, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14557901537476464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1835597312670383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7931577307051965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1469707641444196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0941650413723105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30521411227442163, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4360267405680078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1863891200843333, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15052870971056415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6030141522444057, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08082689047672853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.323652911989767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1342069089425753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5021916280397911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.026931599451108457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9639317211486207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9122392547323985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9585741151030802, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4730268213767128, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35370446423568136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2759657279463563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1882027420820967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5021916280397911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5410493926742952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0393270604069003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5188704170917038, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20564529200171627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43636556644024105, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6316723206561761, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.323652911989767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1342069089425753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7923157048475724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8052681895681901, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1318309779471414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15569501988482667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.095809044049112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20564529200171627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0636292985231184, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.864325536505681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.323652911989767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6382036294872055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0941650413723105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.889581363203138, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15569501988482667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8369844226661756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20564529200171627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2998528216539278, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6283494408530881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2754244739652085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8017199221011738, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7588368646892569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9542276546077559, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30521411227442163, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4360267405680078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1863891200843333, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2790297876644102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6030141522444057, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24954708188187283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.323652911989767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1342069089425753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7923157048475724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5021916280397911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7616649924301779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12121815428664726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4442804345232925, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20564529200171627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4755848886098288, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35882881644521913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.522079307528536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1342069089425753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6632153623982593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7315939851669988, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44147461050675485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22302643288979632, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.23681873582725, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20564529200171627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4755848886098288, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2721519601905322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2754244739652085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0705205187083533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.457355403380329, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0941650413723105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0476465406726767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4360267405680078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4766809859269454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22639110162650478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.010259338855517691, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14557901537476464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9101002021251643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47840280561724047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8525757262597518, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4799409512702688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2346702399100917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6871269819893806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31571674767217905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6025477553090548, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.02588428145696775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2759657279463563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24962817602315202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5425141755265102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5021916280397911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.482107862309881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4822890481820619, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5188704170917038, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20564529200171627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25743562274531073, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7269194198850388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.522079307528536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1532047051710859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.088132209456897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6568202375801879, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3820734080414266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4248813333283379, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6871269819893806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20564529200171627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43636556644024105, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14557901537476464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2759657279463563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9390147488527747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6885637658581669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8267083818510584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.942641713773849, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11439166461501164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4757564735314577, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7756251721246525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3908563281997716, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1450223729534971, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2206422546093254, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4565290627635301, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4283817590285697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.255392494976112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8764006760734437, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8259507661429797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37890636346734663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.895758348089701, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14557901537476464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3439593958108325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6382036294872055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8777037779328518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7596713133657544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5175731994347958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4360267405680078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6871269819893806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22639110162650478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7292007176009034, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4188523172054439, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2754244739652085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1342069089425753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.088132209456897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16013684330447808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3820734080414266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46193896597166606, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6871269819893806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.279380836874613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7499838511493178, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4188523172054439, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1094944057759224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08842287093453005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.088132209456897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.446598013764461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5410493926742952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.024072729042881186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.062432612543065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20564529200171627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43636556644024105, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4188523172054439, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2754244739652085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0705205187083533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06340641665005065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6568202375801879, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3820734080414266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14488514515459114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4017296270043946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20564529200171627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4755848886098288, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2721519601905322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2754244739652085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1542445194119786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6089046705330365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0941650413723105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5299789968749475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3798426670948445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4766809859269454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22639110162650478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.010259338855517691, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14557901537476464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.166169027821758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.092656441535018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2519046115541024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.048576497371328575, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44614286990991026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6871269819893806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22639110162650478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3159465843660514, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14557901537476464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8786789191913458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9390147488527747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4406707149451705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6569614040825684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.024072729042881186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4729305735922424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.009252583364434158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5750847014821967, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14557901537476464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0875084753637965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5817527678486502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0941650413723105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3820734080414266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1231641470505567, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6871269819893806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22639110162650478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43636556644024105, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14557901537476464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2754244739652085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6382036294872055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0941650413723105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5545601786632665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4360267405680078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6871269819893806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4210718994058145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2451560980824291, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3868365228856878, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2759657279463563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24962817602315202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5021916280397911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9815849525022105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.310836953555798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5188704170917038, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20564529200171627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25743562274531073, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3828893201342152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.522079307528536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1342069089425753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4230735596348447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6568202375801879, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44147461050675485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.024072729042881186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38573730337142553, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20564529200171627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0768536043217674, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06644163079689969, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.522079307528536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9321879461889526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.088132209456897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3406421485028468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44147461050675485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1364158436170682, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.748972010091393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20564529200171627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4755848886098288, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6316723206561761, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.323652911989767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0677022261274773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3864997127615506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.714282405247645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15569501988482667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6871269819893806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20564529200171627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5569656298038669, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14557901537476464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2759657279463563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24962817602315202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5021916280397911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.037070604419613, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.419198280805909, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4620506626083793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0682786873648444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25743562274531073, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14557901537476464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2754244739652085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6382036294872055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0941650413723105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6832270732521871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44614286990991026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4729305735922424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22639110162650478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5518936598151344, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4188523172054439, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.522079307528536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24962817602315202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5021916280397911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22124891299639682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8110359885133791, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3911201449179316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06603457194246878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4755848886098288, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24954708188187283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.692915721363238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4731975904342719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4283817590285697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4146338919527948, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8764006760734437, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7606589714507624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41944126981550517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.895758348089701, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.047414319599295374, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.522079307528536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1342069089425753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.088132209456897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1270019717188855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5601356242504565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.024072729042881186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6871269819893806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20564529200171627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4755848886098288, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18131141305446993, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2153513218400787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6382036294872055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4029669096133603, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5410493926742952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9865466655866908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.907343288240913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.473379313443563, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6030141522444057, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.02588428145696775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2759657279463563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24962817602315202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5021916280397911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41237960233695825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3278362091215041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6507530005023234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08031665430189094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25743562274531073, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6957389132495617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.468655306488769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9390147488527747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5021916280397911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7616649924301779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4360267405680078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4729305735922424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22639110162650478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4755848886098288, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14557901537476464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2754244739652085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1342069089425753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47835462862956246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0941650413723105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33757182695189075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.024072729042881186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6871269819893806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22639110162650478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4755848886098288, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14557901537476464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.527295576165116, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6382036294872055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0941650413723105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5410493926742952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8290332437438195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6871269819893806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22639110162650478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43636556644024105, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24954708188187283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.082786755564267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4731975904342719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4283817590285697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4146338919527948, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8764006760734437, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7606589714507624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41944126981550517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.298462703772333, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38108174613890083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2754244739652085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6382036294872055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0941650413723105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3820734080414266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1238032397946167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.658126251069807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1826214328285829, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3649807710140607, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14557901537476464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2754244739652085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6382036294872055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861430515839445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2802489355834907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5410493926742952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.247909596633171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0823478743159693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22639110162650478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46190257052327854, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.003750854828817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08725765360283022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.674291425776276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.20673576118219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8093665489462105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6076392461524841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.196085536803103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148793266932318, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7066661410677127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4799015557912033, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3566391877645176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08725765360283022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.930786973541756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0122263085948617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9824247511303525, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6076392461524841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.959707539280202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9366527598714742, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08646862930044322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4799015557912033, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1540640591699614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08725765360283022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4441196665000775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.20673576118219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7543200512665877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.048514298622826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0826042509234446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.440511052801544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15461657945463592, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4799015557912033, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3566391877645176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08725765360283022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.674291425776276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.20673576118219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8093665489462105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6076392461524841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.196085536803103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148793266932318, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7066661410677127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4799015557912033, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.201080521172146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04298679046889886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.674291425776276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.20673576118219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2962382628866915, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6076392461524841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.196085536803103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.269614296296615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1826580015823769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.056737101595831, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.603322676455095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08725765360283022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.674291425776276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.685334843825031, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9824247511303525, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6076392461524841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.959707539280202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0110881968393317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3744352244051078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4799015557912033, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1540640591699614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08725765360283022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.19418664513825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.20673576118219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9824247511303525, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6076392461524841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.959707539280202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3141033273459555, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.674869046370595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.056737101595831, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0577769363959972, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08725765360283022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.674291425776276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9002352160090217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8093665489462105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1402031039877714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.196085536803103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148793266932318, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11588077807245734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4799015557912033, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.603322676455095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08725765360283022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4441196665000775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.20673576118219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8093665489462105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.048514298622826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0826042509234446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8939638940606658, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2706810274457571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4799015557912033, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.003750854828817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1809559381680777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.674291425776276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2133458424397627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8775751790348905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6076392461524841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.196085536803103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148793266932318, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7066661410677127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4279513682031364, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1540640591699614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08725765360283022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.674291425776276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.20673576118219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.780857135310073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.048514298622826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5343690830989476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148793266932318, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1225275249382376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4799015557912033, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.201080521172146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6456989333882923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.674291425776276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.20673576118219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6351808265602477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.755743253392543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.196085536803103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.269614296296615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7066661410677127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.056737101595831, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1540640591699614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.652038242814528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4441196665000775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.20673576118219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.556421767674376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.048514298622826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.959707539280202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8939638940606658, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06731892667206502, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7300368602059892, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1540640591699614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6456989333882923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.19418664513825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.20673576118219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2962382628866915, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.048514298622826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.959707539280202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1404818061816066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1826580015823769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8819176982513013, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5106994580989574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08725765360283022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.674291425776276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9593237958252818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7684875668384323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6076392461524841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.959707539280202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3050059304250872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.046523671955114775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3243528116188323, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.148482108855303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6456989333882923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.674291425776276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.20673576118219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2962382628866915, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6076392461524841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.196085536803103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.269614296296615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9904230470206912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.056737101595831, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1540640591699614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6456989333882923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7177908971928124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2895302946169314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8872867729495816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.048514298622826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.959707539280202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8939638940606658, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1826580015823769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0871776261239268, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.41373852738287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08725765360283022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.674291425776276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1952007237986022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8093665489462105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6076392461524841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2507028357423513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0110881968393317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38055400238360193, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4799015557912033, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6535617449863879, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08725765360283022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.674291425776276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.20673576118219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9824247511303525, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08459989406066959, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.959707539280202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3050059304250872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08646862930044322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44129791347681246, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2443532901751522, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08725765360283022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.674291425776276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8661855656942146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8872867729495816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6076392461524841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.959707539280202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3050059304250872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1897422465477291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.056737101595831, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.169680238198434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9503505685235153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4441196665000775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.484577698278153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.556421767674376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6076392461524841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.196085536803103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.439041402078866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38144099747961885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14760400571282217, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.603322676455095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08725765360283022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.674291425776276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.685334843825031, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3655891191105287, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5933456652639832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.196085536803103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0110881968393317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2347365752178332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9194001022624863, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5973781532832074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5879771649958877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.674291425776276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.20673576118219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2962382628866915, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6076392461524841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.196085536803103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5214782511323102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7066661410677127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7455860045110616, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.603322676455095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08725765360283022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.19418664513825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.20673576118219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2962382628866915, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.048514298622826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14742680463825808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07251294891214655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09269579210179213, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.056737101595831, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3566391877645176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08725765360283022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.674291425776276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.570430143274472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9824247511303525, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6076392461524841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.247296128680179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3050059304250872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08646862930044322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4799015557912033, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.603322676455095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08725765360283022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.431392096755024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8815837453808135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1187192186473163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6076392461524841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.196085536803103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0110881968393317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7066661410677127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.029400608504606573, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1540640591699614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9406008952856938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.209830082644931, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9860653096271514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3655891191105287, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.048514298622826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.48978870508661, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44242607217881424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1826580015823769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9194001022624863, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9105836540849386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08725765360283022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.674291425776276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9860653096271514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5827251333814443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.048514298622826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15771078166420938, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8004054941376519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7066661410677127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9194001022624863, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.201080521172146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.652038242814528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4441196665000775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5701575882860352, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.418567728583641, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6076392461524841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.196085536803103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.269614296296615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6009103637552489, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14760400571282217, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4976923526217678, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08725765360283022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4171314921853115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.20673576118219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.25938339774507846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3168459725280227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.959707539280202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148793266932318, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1826580015823769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.056737101595831, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3566391877645176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9406008952856938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1812277078226487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9860653096271514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2524394386426956, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6076392461524841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.959707539280202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8004054941376519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1826580015823769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4799015557912033, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1540640591699614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6456989333882923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7177908971928124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8612000133452429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8872867729495816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5809735283719097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.959707539280202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3463464396504381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7066661410677127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.056737101595831, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7915582902395606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6456989333882923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.674291425776276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.20673576118219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34665002767443953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6076392461524841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.472293448618067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.269614296296615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9875029414036756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14760400571282217, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1540640591699614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24672285230086882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4441196665000775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.20673576118219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.556421767674376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6076392461524841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.196085536803103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8939638940606658, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7066661410677127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1210589920998717, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05661111501963223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08725765360283022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.19418664513825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.20673576118219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8093665489462105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6076392461524841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.761613211799588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6104685674130637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8072332340249282, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6057125386323878, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1540640591699614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6456989333882923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9725452782578397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2895302946169314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8872867729495816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.048514298622826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.959707539280202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9732975196010256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10427055596183889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0889828468374882, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.673158746753037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08725765360283022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.674291425776276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.685334843825031, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8093665489462105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4498337279279565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.196085536803103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0110881968393317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7066661410677127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4799015557912033, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8491603395772218, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08725765360283022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.674291425776276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4821484957555087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9824247511303525, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6076392461524841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9127475803246472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3050059304250872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37058224991912847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4799015557912033, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 2
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10063, 10076, 10080, 10081, 10082, 10092, 10099]
    representative:
      id: 9927
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.23466497771220987, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.2759657279463563, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.1342069089425753, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8987042051813217, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5359667620333878, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6583653597792138, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.41778861783888654, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.40414280713297, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.20443736678306001, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.10018867270374998, enabled: true}
  - id: 23
    best_fitness: 10
    last_improved: 87
    created: 87
    members: [10062, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10077, 10078, 10079, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10093, 10094, 10095, 10096, 10097, 10098]
    representative:
      id: 9990
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.1540640591699614, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6456989333882923, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.19418664513825, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.20673576118219, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.0979754207071006, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.048514298622826, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.959707539280202, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.1404818061816066, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.1826580015823769, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9966350503337578, enabled: true}
champion:
  fitness: 10
  generation: 2
  genome:
    id: 295
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.012733719003959088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9845843233768712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25623033879308516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9796790112817584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0018534937985994586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2297542403673815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5024890321045488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.28210304133884884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.254389008491833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8390840413227317, enabled: true}
history:
  - [0, 6.410129324869725, 0.08141143774990807, 0.6489504552284557, 0, 92, 1, 6, 10, 0]
  - [1, 9.77340400350031, 0.19390136808889935, 1.1647712542086468, 0, 125, 1, 6, 10, 0]
  - [2, 10, 0.31722513988551926, 1.4371915169984448, 0, 295, 1, 6, 10, 0]
  - [3, 10, 0.6050142161829233, 1.564423007127469, 0, 300, 1, 6, 10, 0]
  - [4, 10, 1.2152276879900454, 2.335262672030727, 0, 400, 1, 6, 10, 0]
  - [5, 10, 1.0934824910265715, 2.2292895871945166, 0, 500, 1, 6, 10, 0]
  - [6, 10, 1.7137021427214472, 2.432678529360936, 0, 600, 1, 6, 10, 0]
  - [7, 10, 1.7257446820435447, 2.46548700153164, 0, 700, 1, 6, 10, 0]
  - [8, 10, 1.7089263801475314, 2.631552036029527, 0, 800, 1, 6, 10, 0]
  - [9, 10, 1.688660944289606, 2.340806708367386, 0, 900, 1, 6, 10, 0]
  - [10, 10, 1.7035727735608739, 2.182497467278723, 0, 1000, 1, 6, 10.01, 0.01]
  - [11, 10, 1.573569908250046, 2.1454241210431695, 0, 1100, 1, 6, 10, 0]
  - [12, 10, 2.0437828196551826, 2.315919868025166, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 2.0482510662487012, 2.486984978218329, 0, 1300, 2, 6, 10, 0]
  - [14, 10, 1.7548311492520523, 2.2584561608610993, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 2.282620230802192, 2.6497404369084285, 0, 1500, 2, 6, 10, 0]
  - [16, 10, 2.1840378235814195, 2.5654984154714087, 0, 1600, 2, 6, 10, 0]
  - [17, 10, 2.3788631006970204, 2.552239630607725, 0, 1700, 2, 6, 10, 0]
  - [18, 10, 1.9798517033873548, 2.154925750095233, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 2.016168354377884, 2.461296044461383, 0, 1900, 2, 6, 10, 0]
  - [20, 10, 2.7166566389905302, 2.414078488346813, 0, 2000, 2, 6, 10, 0]
  - [21, 10, 1.9199922664633668, 2.2939072823786617, 0, 2100, 2, 6, 10, 0]
  - [22, 10, 2.9354442812984805, 2.78463860664072, 0, 2200, 2, 6, 10, 0]
  - [23, 10, 2.522010408137464, 2.6724550061244474, 0, 2300, 2, 6, 10, 0]
  - [24, 10, 2.4708099043558547, 2.5216368337890254, 0, 2400, 2, 6, 10, 0]
  - [25, 10, 2.7821153636213967, 2.881587242046564, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 2.603256520928816, 2.7990833914088755, 0, 2600, 2, 6, 10, 0]
  - [27, 10, 2.3771788528110362, 2.6818086176877163, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 2.785091559277385, 2.765130124470243, 0, 2800, 2, 6, 10, 0]
  - [29, 10, 2.5738606353910023, 2.6760795713909085, 0, 2900, 2, 6, 10.01, 0.01]
  - [30, 10, 2.9648598361860103, 2.7314032854075525, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 3.0345147348419657, 2.5157973049464597, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 2.495469658506858, 2.771155691525132, 0, 3200, 2, 6, 10, 0]
  - [33, 10, 2.666185722423724, 2.7360535719188612, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 2.692006347569583, 2.682211032374757, 0, 3400, 1, 6, 10, 0]
  - [35, 10, 2.427360588386038, 2.595705369304894, 0, 3500, 1, 6, 10, 0]
  - [36, 10, 2.776674919796168, 2.707674499737487, 0, 3600, 1, 6, 10, 0]
  - [37, 10, 2.2004326792124282, 2.2013988284449097, 0, 3700, 1, 6, 10, 0]
  - [38, 10, 2.6255292195195223, 2.9423766849328814, 0, 3800, 2, 6, 10, 0]
  - [39, 10, 2.456551276313709, 2.4464142205622843, 0, 3900, 2, 6, 10, 0]
  - [40, 10, 2.2895464796784943, 2.783933061297708, 0, 4000, 2, 6, 10, 0]
  - [41, 10, 2.6131892382882462, 2.759896661498574, 0, 4100, 2, 6, 10, 0]
  - [42, 10, 2.43454522456766, 2.7806274088973115, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 2.0069453474636374, 2.4960200554838687, 0, 4300, 2, 6, 10, 0]
  - [44, 10, 2.283797687559586, 2.2351472830422123, 0, 4400, 1, 6, 10, 0]
  - [45, 10, 2.8549568773723917, 2.8372229232170723, 0, 4500, 2, 6, 10, 0]
  - [46, 10, 2.5134393149851757, 2.6897573637736056, 0, 4600, 2, 6, 10, 0]
  - [47, 10, 3.0671751309831206, 2.9671265180884983, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 2.5314149176858987, 2.981491896405755, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 3.221500100837821, 3.2554591492840714, 0, 4900, 2, 6, 10, 0]
  - [50, 10, 2.2207145601456575, 2.9213340764834412, 0, 5000, 2, 6, 10, 0]
  - [51, 10, 1.7968599018730678, 2.9812086143164542, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 1.8744958787748347, 2.8296039418231804, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 1.53233151504618, 2.3914810474692563, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 1.6457379929386757, 2.5992116740565625, 0, 5400, 1, 6, 10, 0]
  - [55, 10, 1.799290402470607, 2.637521400908505, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 2.0417425741753106, 2.4915478117343848, 0, 5600, 1, 6, 10.01, 0.01]
  - [57, 10, 2.3153606196179597, 2.8344543793193573, 0, 5700, 1, 6, 10, 0]
  - [58, 10, 1.8471021835125567, 2.5720808912135187, 0, 5800, 1, 6, 10, 0]
  - [59, 10, 2.4784054124274526, 2.6783592383816557, 0, 5900, 1, 6, 10, 0]
  - [60, 10, 2.5558994214096837, 2.869169007483783, 0, 6000, 1, 6, 10, 0]
  - [61, 10, 1.8895138888877476, 2.6749200431784135, 0, 6100, 1, 6, 10, 0]
  - [62, 10, 2.1533470766754768, 2.7642075784605273, 0, 6200, 2, 6, 10, 0]
  - [63, 10, 2.342039544085783, 2.7915893417424154, 0, 6300, 3, 6, 10, 0]
  - [64, 10, 2.488179258697984, 2.5280595142331426, 0, 6400, 1, 6, 10, 0]
  - [65, 10, 2.0841997929019063, 2.2659355419882576, 0, 6500, 2, 6, 10, 0]
  - [66, 10, 2.4023317421513126, 2.5440015625354104, 0, 6600, 2, 6, 10, 0]
  - [67, 10, 2.197549682309808, 2.186209088498228, 0, 6700, 3, 6, 10, 0]
  - [68, 10, 2.031917497551812, 2.281626345625647, 0, 6800, 2, 6, 10, 0]
  - [69, 10, 2.8144670803979692, 2.779806632158533, 0, 6900, 2, 6, 10, 0]
  - [70, 10, 2.403048508836621, 2.638643874019776, 0, 7000, 2, 6, 10, 0]
  - [71, 10, 2.197405816438018, 2.2468300497323432, 0, 7100, 3, 6, 10, 0]
  - [72, 10, 2.072056280947459, 2.600001207054075, 0, 7200, 2, 6, 10, 0]
  - [73, 10, 2.1493530125614417, 2.686958696489833, 0, 7300, 2, 6, 10, 0]
  - [74, 10, 2.2480143726934676, 2.7405080502045345, 0, 7400, 2, 6, 10, 0]
  - [75, 10, 2.1514099794366994, 2.7404996965111823, 0, 7500, 2, 6, 10, 0]
  - [76, 10, 2.4683268804831475, 2.8369268757928605, 0, 7600, 2, 6, 10, 0]
  - [77, 10, 2.666291724129897, 2.754486027568989, 0, 7700, 2, 6, 10, 0]
  - [78, 10, 2.483564594028304, 2.8473383601768436, 0, 7800, 3, 6, 10, 0]
  - [79, 10, 2.4481437907919332, 2.882495808111339, 0, 7900, 2, 6, 10.01, 0.01]
  - [80, 10, 2.700690721981816, 2.711436586171517, 0, 8000, 2, 6, 10, 0]
  - [81, 10, 3.091213002168097, 2.9066384490921697, 0, 8100, 4, 6, 10.01, 0.01]
  - [82, 10, 3.692530191504472, 3.32291988043856, 0, 8200, 4, 6, 10, 0]
  - [83, 10, 2.687071095281961, 3.231774864877756, 0, 8300, 3, 6, 10, 0]
  - [84, 10, 2.816169881206918, 3.2850606254384145, 0, 8400, 3, 6, 10, 0]
  - [85, 10, 3.219546659127809, 3.5086054847860475, 0, 8500, 3, 6, 10, 0]
  - [86, 10, 3.1694246397627035, 3.3936903304161286, 0, 8600, 3, 6, 10.01, 0.01]
  - [87, 10, 3.074584014510041, 3.0682533570976767, 0, 8700, 3, 6, 10, 0]
  - [88, 10, 2.9327633877646804, 3.808726955766501, 0, 8800, 3, 6, 10, 0]
  - [89, 10, 2.6835012093658235, 3.487395712180345, 0, 8900, 2, 6, 10, 0]
  - [90, 10, 3.0453403984621428, 3.592075664722473, 0, 9000, 2, 6, 10, 0]
  - [91, 10, 2.7615937240999573, 3.295385691759609, 0, 9100, 2, 6, 10, 0]
  - [92, 10, 2.6346373819803914, 3.4314721132767514, 0, 9200, 2, 6, 10, 0]
  - [93, 10, 3.145363894009094, 3.635326424262601, 0, 9300, 2, 6, 10, 0]
  - [94, 10, 3.298576417610726, 3.623841500995246, 0, 9400, 2, 6, 10, 0]
  - [95, 10, 2.936996102626837, 3.413982674319699, 0, 9500, 2, 6, 10, 0]
  - [96, 10, 2.4325364119346626, 3.2129704727024544, 0, 9600, 2, 6, 10, 0]
  - [97, 10, 2.921574936094549, 3.6783940292653967, 0, 9700, 3, 6, 10, 0]
  - [98, 10, 2.819084853655701, 3.1554547676007907, 0, 9800, 2, 6, 10, 0]
  - [99, 10, 2.7606770213100384, 3.411789214565564, 0, 9900, 2, 6, 10, 0]
# checksum 448b559623857c5c
