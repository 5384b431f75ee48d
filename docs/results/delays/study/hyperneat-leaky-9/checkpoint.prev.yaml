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

rng: 11270964845790568994 7373878550404552766 12793076504129587059 9383948065972015682 49061715664854104 10401165073249076237 4292250556138981022 3343794423836764621 2868427960652333829 3490088012042950552 11936343379502373355 11294715419465583121 3410021721986659956 8958632467473508497 5922939626783832025 6559537890777445345 4862831113114764561 5089841674192784129 16459474544575797372 6758396109285439879 4117281704918594026 5492987050508674828 17553752774549405572 5361434684400773749 16078283064135962345 647255384200383425 14001427738264761841 462089920071430772 11896802222062874742 8669597498301033493 3233470143337858572 5263157032234563402 4122430371856732146 17256916886463671018 10525628463716081585 15277175692141043650 4635882153914373661 17229280013345156781 5533698637223047859 1899438706139598024 12237921486567343993 5139381730569722434 11046423815864042395 16424335685533643586 4803636699118056666 11593057353719288304 2928077309511850605 9221578258772460937 1366068574402601785 8329750186831978595 11116952301942007093 17777803700068323634 1666127631780517126 16583164737484181039 15185771463591528295 14617777854400478053 10281973611210556635 9575253424197902125 6818760542673665485 11413262255248988694 12503332106291765640 17751459203582840351 375565238576253153 3077317092986448287 5201139504555940257 10599347975361130482 12450577275246177588 1409343643593710340 6884516490037212722 280052690503971464 12152530679618159088 3444098366701166481 16820158909901159426 15023077420486596123 16999986107405669427 10256665258837948922 1734999214100473043 7958072999368204900 17303429858934049510 6752921969550160261 11838598391752307886 5063539057326109341 16296676949320144257 15045431937552113759 15247652801338730257 13652408418823544212 4320014868175456094 9971989752236286583 14442605877381427107 7841857902421709233 13199015460705604336 7340353352377269082 1942758892193669376 12614914713661694908 4946200627905233897 12288806780976351887 4872888915825380094 11399243012985869898 8429923525397701791 8736398306595220322 6171276168534596341 11203817685681526403 7029594410875665600 8540772956262066750 17353368743480947917 13577285469325730469 8143668870044600769 4775734654566849541 12131490541963658674 15992839953323698060 355427265234836444 13136034850501119981 14225046681759014726 16819884485071671859 17381094444455803003 3332069151761649911 13486014653857942490 7152676063580344000 11478201843863297082 16342874990599646651 13826544361910840573 10753680044537217752 178643867226616811 412819921827105847 15169463373228518402 2639256722272801190 13498973803308809523 4904617869578877344 13476493730343232188 11794738132846000756 5886569167376116108 14724213771088040140 7111458144304036595 8816675974372752629 17852414584117827301 15188177879019265885 14375220860563523311 8440587586912344448 11145354838250411009 13560569100519077141 11042953096740047881 16862699036886661132 12450119875371503682 14134094015394568060 4209633395684910001 402908570100145495 4405930603164323505 9814348013003459429 3832716668312399744 9384419633874719164 13555361351814475985 2210621234653980044 9439844367290038796 8891465404814018771 11503627576306096195 837421131415664922 6160663496029484717 14573789110991623196 3800131756522519861 17210296787763537431 1035300352204810989 12845594503724595043 9922827774122371620 2486603873914641447 13611096152557734251 6168676661798166571 15266463035900966459 27654874942681854 5434986151693283116 5174466239944964306 9768231968706419768 9192528095887072378 11100430935421934052 16446007767028411278 11331445966233252249 7066589777461760035 9567302542969120857 16008455966558929618 14919649873876601559 5134030362409196685 15271208595591125421 4413058966317301506 8309471488628132348 10826782506121322686 4156386015983215776 9637150233782295868 5880694207324322017 8498456766175506902 4602857972867507484 11187871560525891798 14399382557637728850 9384306296088740724 7002269757425001731 511616100368154829 12355340844546268230 4913818236762441849 2730361436441129905 10976693069516678348 2803754432665036742 16828223362157306346 14198120143540998570 4441640536747177551 4015891970023979511 3842154332687664220 16717452930583187682 5033036650530252819 11019232218442433480 5113143810801468933 17132861038371968474 17198905031078618598 15762611546206706781 4439114350000183836 9563837198952887963 12527858544699127743 3061704926446813622 8744952704114267650 9184429996367866644 9431753821918195024 14259548250298341259 12274892963741047618 4108596648994464225 16579158606742613262 13315181690149421943 11940451911671161290 9693594088764485718 10472004335116595489 13540667182044702825 13201143965142588625 8278421457506005668 12908463645366608786 7970218893548560121 14782563989951342357 11742474973450841987 7560849243686772804 6515216879076707415 10786592617121205137 11613734603186923925 16901669259436092667 14390645466333613105 3069402226154473478 1122922364517358287 9886955885135893081 491375813075845509 2326223267258398561 2101375561371625749 584980262973341004 1346192807109564897 8228829387231229887 16348891315377789821 9485646099090567694 5114197354923455421 2178055030333669831 16324523036845767897 12031851415472110395 2137929837011245489 1058027515406635371 4213310162478905018 6539744984130657362 10278552957006310775 2228427538608750001 8503925275343254145 4141503828727998472 11251497321758294903 4618430324168344730 17535554365981958061 5811026007551640183 9164257574662130396 18349583270445810469 16126977480088693753 8599351905047840593 13459901708233316387 3407637700605041346 13414018772406516212 1519808354640402597 5675106746958134251 10930593140674732554 17829018645059505747 10010122881152683243 7841947044934428393 971083790316461326 2893010729136704877 9541706476456054711 8096773921997965237 4828363087534119857 17488779801966868808 11842396840207617822 11302228079374622647 8203322717143897075 4531133195181515381 9432537320475540721 4042436179524168339 8261229105401518807 8567025757362792471 5348842994929614427 18387237445779929211 894380414875660773 5343813250206677682 16922302288709675072 8915980870968908814 97452176099875678 9577967040124923378 8852928002005541079 16108036714565257682 17981231262890017339 9423968340363962090 2216226271271303303 5390476346666982321 6232725903177904666 13307691653461386479 9702320708801540909 2741797826177992299 7887501675203536907 212
next_genome_id: 10000
next_species_id: 20
threshold: 6
innovations:
  next_node: 16
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [0, 15, 26], [1, 5, 1], [1, 6, 6], [1, 8, 12], [1, 10, 16], [2, 5, 2], [2, 6, 7], [2, 11, 18], [3, 5, 3], [3, 6, 8], [3, 7, 10], [3, 12, 20], [4, 5, 4], [4, 6, 9], [4, 13, 22], [4, 14, 24], [7, 6, 11], [8, 6, 13], [9, 6, 15], [10, 5, 17], [11, 5, 19], [12, 5, 21], [13, 6, 23], [14, 5, 25], [15, 5, 27]]
  splits: [[0, 5, 15], [0, 6, 9], [1, 5, 10], [1, 6, 8], [2, 5, 11], [3, 5, 12], [3, 6, 7], [4, 5, 14], [4, 6, 13]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.04239831266389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3326476879024399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5016355577334262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0829585813319174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9519506749657859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.14971786407658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6450917129216032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6342447221515652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.862491794414246, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.31938325444041, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7342358996613795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18650525420968378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0465119487260024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9519506749657859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5209237182306106, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17065515251898014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6450917129216032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6342447221515652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2367528232232656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12177798545620089, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9092527039621994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.868212279339327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6268478559430926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0057702847622052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6834225994648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.862491794414246, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4161631468072319, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021935192728580133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8464067681968875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2369766630328596, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3742378076329242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34725211505429465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9956413077734455, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7443533647902525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22532004618708656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.606808586737843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8983980465896548, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1558424307288526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1447305216859627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6498489956587703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1880191726859775, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2367528232232656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3086563470153476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7323505944326871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.868212279339327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3170358781227463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.862491794414246, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0558025724594677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5070977940423739, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.477306819258806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.011671466391711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0457150238924124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4742312704842513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.27510015839622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2360909489087295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3840484031213967, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.364920859660632, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3326476879024399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021935192728580133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.050064229231963964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47673199368116104, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.14971786407658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8446661644786595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47628149585329305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6342447221515652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9956413077734455, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3730440156929533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7391927387589674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5901720755101247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7315194648508014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04743016292516744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1224855301556285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7273434721173163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3592826459095462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2244259136429698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.011671466391711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.865607508534572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.14971786407658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.27510015839622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6342447221515652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9168865452183251, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9312833339110806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6748339073331165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.476886144532789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3683397715484455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3682453239383875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0558025724594677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.477306819258806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6673167944217675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0457150238924124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3023009364652718, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9558251633437664, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2360909489087295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.642786533663118, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.984378874379061, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2932213017174031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9229474455269295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0829585813319174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -6.234053976284787, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2597677816727018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6342447221515652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0559592030006002, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.047126706656077655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.039502006636913056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021935192728580133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8190848329057243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9970905863979647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16846416090573468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5719539059915555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.558594289426535, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5901720755101247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1086075681500516, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7341189838306919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04743016292516744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1224855301556285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09241780056290366, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6029566444634573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0582170415635566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3086563470153476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0850352202805225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.626436937577068, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14671113640038347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.045598886872433575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.535659330383947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0109509206856953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5311266653760436, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5213475288419669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4121018560393443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8880387284803968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2492104374554474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1815040563003165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0198380765072552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5016355577334262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.267393533894178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9519506749657859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49041339650999255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2888666551282263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7268021768708565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6116302727949845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20717462308346501, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.060688310103744314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4121018560393443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8841063669684184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.694266057371618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16787539957388264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9019318103013001, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.850187563248445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.394629044038528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6509825049409117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5248724465448724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18024188833747512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1815040563003165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0582170415635566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5573344529167508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16540316363017815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6792577589763974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.14971786407658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3023009364652718, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6508785332291442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5601115413841338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4822140510091364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22532004618708656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6045203046960667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8890975418269753, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4735432738991545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27454067255990927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8607534089475366, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34725211505429465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6983017689119535, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0582170415635566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5070977940423739, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7008916035432046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8129978233284354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5209237182306106, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36514055456985806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.535659330383947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7729049483325878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7375618798848844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.039502006636913056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021935192728580133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0829585813319174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9519506749657859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19222847597876547, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6342447221515652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.862491794414246, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0582170415635566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3291494277638145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5386907416308553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7341189838306919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8533023505857869, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17065515251898014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.535659330383947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6029566444634573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27762316643860685, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2494725987531266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6748339073331165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9092527039621994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0838746637023111, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3197207715414996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3682453239383875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9351632252375177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.862491794414246, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6333038032548608, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.011671466391711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7779843453240283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8502171278789968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2508530724325195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17307843765570197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23786494898284313, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4190064809687981, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6898773921265458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4121018560393443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8880387284803968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06261147821287483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08130975317198219, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1815040563003165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5213475288419669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4121018560393443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0813983328652275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39122962389125426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.106148049109824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2887359915663308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6374716735666064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8890975418269753, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7341189838306919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9361290978791241, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34725211505429465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17307843765570197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5314890297214386, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27163103322590326, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3086563470153476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29062892754571923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7323505944326871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.626436937577068, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4654678437399693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8362718598795886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3170358781227463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0610636365210793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5311266653760436, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4362422734014024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3291494277638145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3655411796963088, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1796167409445695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17065515251898014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34725211505429465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4245923854270588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3859659549265926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.42216352354950876, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2526717723234122, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.101490456505847, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5041542027442225, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5209237182306106, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17065515251898014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34725211505429465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6029566444634573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7002499574713247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9759877002048989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22568520252555468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.476886144532789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8728044802960182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3682453239383875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.661035913400695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5880781659248189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.941327134638789, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4015139535198764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.816758042002628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0457150238924124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1670522476558314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2597677816727018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9941835023353038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4625020212791155, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.643952854189827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6045203046960667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.447389071794513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7341189838306919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27454067255990927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.560424258774042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34725211505429465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3096294762477725, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8182817040271708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33036876289052336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9758624956022774, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31926007112743165, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7918694021977276, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5070977940423739, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.477306819258806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8880387284803968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1444910915799521, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.27510015839622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5416599930575288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7274768848015187, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7381563907849211, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4046683555768296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7240474133928076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4070912078916806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7273434721173163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8381601816992534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5961168779801014, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2367528232232656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5573344529167508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15611306691826027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9092527039621994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.868212279339327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8060285804492984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7750397216455859, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.862491794414246, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6703434000132273, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5070977940423739, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.477306819258806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5817740355823812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1444910915799521, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6955440733241014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2360909489087295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7243263080669315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22532004618708656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.793746235681189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8664852945025704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34107290921071554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3690566145444905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3251599952062962, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.49704701065289525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.011671466391711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5593087889197624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9817494306618461, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9827963980450483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.27510015839622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1815040563003165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1880191726859775, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7381563907849211, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021935192728580133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5248724465448724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1815040563003165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.015641893591172518, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0582170415635566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6046988407867582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.793746235681189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7173836183282714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3023009364652718, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2597677816727018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7729049483325878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.90873347392606, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0558025724594677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08508958047122361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.477306819258806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.011671466391711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0457150238924124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19425378446802333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.27510015839622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2360909489087295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5749011048226795, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7243263080669315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22532004618708656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1988396114549986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6673167944217675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.653029049008674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1558424307288526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34107290921071554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7010239726173084, enabled: true}
  - id: 9947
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
      - {innovation: 0, source: 0, target: 5, weight: -1.4284397851596329, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3291494277638145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8282982125334422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12501851647466888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.144615427520141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8999595647778484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16300714776533687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8464067681968875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9086836175040727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0785122009804837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9941835023353038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9956413077734455, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6627720507501516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29019376446578815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6673167944217675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5209237182306106, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1933572861996724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3505760972783134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.717499974388595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.04239831266389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08232012170837982, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5617844999993051, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0829585813319174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0633611812015078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.14971786407658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9789462052236542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3918532097624743, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6342447221515652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.862491794414246, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4284397851596329, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5470591444221987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.793746235681189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23153517306434257, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9941835023353038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.075413875017677, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.04239831266389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3326476879024399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2489681474366412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9519506749657859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0457150238924124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.27510015839622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17307843765570197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.862491794414246, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8999595647778484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4101223153757961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.793746235681189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8880387284803968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8129683264217651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7268021768708565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6834225994648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4567319542753494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6748339073331165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7199738256442301, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7341189838306919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8728044802960182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3682453239383875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05333035740782632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5314890297214386, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4284397851596329, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43210528387094177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3154153521571652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3655411796963088, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1002400991852075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1176169881050204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.04239831266389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.009439018007135758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021935192728580133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0829585813319174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.857707570066891, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.720345624419984, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8777844719733827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2441965152371821, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7381563907849211, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0595076233820353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1581959981320598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1703299168711796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0457150238924124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2863591023101313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.27510015839622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9941835023353038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8999595647778484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3056616687300327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8645458360524082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2983216667213275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2597677816727018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9941835023353038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4625020212791155, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5573344529167508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1619828867574078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.868212279339327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.14971786407658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6342447221515652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2946396278966922, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0582170415635566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.334335181564132, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.234806740418186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.793746235681189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2597677816727018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2360909489087295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1880191726859775, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7243263080669315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4400299639862906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40888977868143117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4167794563374811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4441367467984696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46685976519053657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17065515251898014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34725211505429465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2503564118984444, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6703434000132273, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.26352571294565497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1770147865729467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8880387284803968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0457150238924124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2360909489087295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1880191726859775, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5513062774077817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3291494277638145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8880387284803968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5209237182306106, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17065515251898014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34725211505429465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1815040563003165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5339918510217647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9854865916771836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.245139919586505, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.476886144532789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4562168695130519, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3682453239383875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9069220930864313, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0582170415635566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5070977940423739, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8705912599324535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0901669484682905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.364519707184737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8900907313033164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36511204542596004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.535659330383947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2360909489087295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1880191726859775, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22532004618708656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5213475288419669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6673167944217675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28472015440954856, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7712714439950558, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0761178284304207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8728044802960182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3682453239383875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5213475288419669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4121018560393443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.868212279339327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43002235275275336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1815040563003165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4116378379520946, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.14488900189445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5573344529167508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9495944655178956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9092527039621994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.100221740401813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.14971786407658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3990935872917258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2586812461414865, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.862491794414246, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.04239831266389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.34105103759503114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5016355577334262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.101490456505847, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7341189838306919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.14971786407658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34725211505429465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4358160242900347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0558025724594677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.477306819258806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.011671466391711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4132746440529649, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5134203550142273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4742312704842513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08108433187752062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2360909489087295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1880191726859775, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6822504937205353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6673167944217675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.721117090240535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34107290921071554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17307843765570197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2718321309786467, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2962949281415916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5842517460333299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5062024559850314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4305821817416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.721117090240535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2217022553427694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9850123459003084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.27510015839622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17307843765570197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8381333384516516, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0582170415635566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7008916035432046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8880387284803968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5209237182306106, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13668145482686161, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6323470281633412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7729049483325878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8999595647778484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.02489278893903918, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7850905426315575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8654273353440269, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2597677816727018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9941835023353038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4329944518077944, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0582170415635566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.005164778629242361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7544785475660136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.011671466391711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7601062883225853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4742312704842513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9391792009244964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07068875210309145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4089295907438939, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0582170415635566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22532004618708656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9811482052003677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8770680390701715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8900907313033164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1558424307288526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34107290921071554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7037993726369023, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1880191726859775, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.043666127628506, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19256563805885651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021935192728580133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7603472627562944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8880387284803968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5248724465448724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1815040563003165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9956413077734455, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2367528232232656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021935192728580133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9092527039621994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8880387284803968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7017500495894864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8129683264217651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7268021768708565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4617753065645938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.04239831266389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3326476879024399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5016355577334262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.002572236133209, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9101370632900811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8433672812955186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.27510015839622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7841404403318291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1880191726859775, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5349366484441287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021935192728580133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4473375472887773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1815040563003165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.980050350997141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29019376446578815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.793746235681189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23899478042249425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9941835023353038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1049038414506499, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4284397851596329, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29019376446578815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3655411796963088, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1002400991852075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23153517306434257, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8721358566239577, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0582170415635566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6822504937205353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7008916035432046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.011671466391711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.721117090240535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0457150238924124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3023009364652718, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5765473584611024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7729049483325878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1880191726859775, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6748339073331165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5594905809321142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8728044802960182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3682453239383875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3144085856492354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.032783734652027996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3655411796963088, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1002400991852075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03872121926267763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021935192728580133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8464067681968875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8880387284803968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9526333776736529, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5248724465448724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.535659330383947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7729049483325878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6748339073331165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8728044802960182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3023009364652718, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.535659330383947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7729049483325878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4284397851596329, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29019376446578815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3655411796963088, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.797433089237394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12405928487973883, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1002400991852075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23153517306434257, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.034826113468785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.793746235681189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.965089570822321, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2597677816727018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9941835023353038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4625020212791155, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6036119273611722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4871473542653813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9092527039621994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.868212279339327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.14971786407658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6450917129216032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2483187544552297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.862491794414246, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021935192728580133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7835373266953838, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7102848484323809, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.995392862756811, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5466603113516013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6450917129216032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1815040563003165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1303609417835894, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0558025724594677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5070977940423739, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.477306819258806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3887523777344835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0457150238924124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.216457860922437, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.27510015839622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04083424075847497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1880191726859775, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5946091673186573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9501199321181217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.793746235681189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.720775370650313, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0443242005540034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2597677816727018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9941835023353038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.425037443679777, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0582170415635566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46966358313998374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021935192728580133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8464067681968875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8880387284803968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5248724465448724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.535659330383947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7729049483325878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3039794734334573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021935192728580133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.140395768781302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49041339650999255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8129683264217651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7268021768708565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6834225994648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2285230062007377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9614520037762346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021935192728580133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9294278351785927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24304329732891738, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8129683264217651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7268021768708565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6834225994648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32064758391788806, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7002499574713247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3086563470153476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44889291325070835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7323505944326871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8880387284803968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49934577894394894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3170358781227463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5690153851404645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.626616830147062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8438313609431083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6944396256565977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.283606044524425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8900907313033164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.535659330383947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2360909489087295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1880191726859775, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 9
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9883
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.04239831266389, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.22532004618708656, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5016355577334262, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9519506749657859, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4114134000880511, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.862491794414246, enabled: true}
champion:
  fitness: 10
  generation: 9
  genome:
    id: 982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
history:
  - [0, 0.33193518169248, 0.004066489783467193, 0.033734715142171565, 0, 51, 1, 6, 10, 0]
  - [1, 1.2148291877122939, 0.01909843489588085, 0.1294860252959659, 0, 121, 1, 6, 10, 0]
  - [2, 1.2148291877122939, 0.012317045797158253, 0.12086306242636435, 0, 200, 1, 6, 10.01, 0.01]
  - [3, 6.331032400022574, 0.07777929238098129, 0.6401498656408949, 0, 374, 1, 6, 10, 0]
  - [4, 6.331032400022574, 0.08343737561870938, 0.655219487343195, 0, 400, 1, 6, 10, 0]
  - [5, 6.331032400022574, 0.11706375295957526, 0.7271837439279225, 0, 500, 1, 6, 10, 0]
  - [6, 6.331032400022574, 0.0640302592898661, 0.6298716721928707, 0, 600, 1, 6, 10, 0]
  - [7, 6.331032400022574, 0.1527942572220919, 0.8240972981525547, 0, 700, 2, 6, 10, 0]
  - [8, 6.331032400022574, 0.1363634614121109, 0.807421106458811, 0, 800, 1, 6, 10, 0]
  - [9, 10, 0.17594115559448775, 1.175996694286813, 0, 982, 1, 6, 10, 0]
  - [10, 10, 0.1211540269235218, 0.9980068415614434, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 0.24206344055241108, 1.3188797736691438, 0, 1100, 1, 6, 10, 0]
  - [12, 10, 0.3442613057236926, 1.4099404123659953, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 0.31194738284338824, 1.2908508564761794, 0, 1300, 1, 6, 10, 0]
  - [14, 10, 0.36436054690347547, 1.340435901055353, 0, 1400, 1, 6, 10.01, 0.01]
  - [15, 10, 0.5602702261152254, 1.7993212036191217, 0, 1500, 2, 6, 10, 0]
  - [16, 10, 0.44861746079644144, 1.514678936431998, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 0.32912771148922926, 1.1847523217035114, 0, 1700, 1, 6, 10.01, 0.01]
  - [18, 10, 0.42598378155247796, 1.4677889458124138, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 0.46380076248142743, 1.5056938746683894, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 0.6090390193561032, 1.927644057865461, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 0.6307744770164014, 1.8822524502267175, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 0.45539073633480315, 1.6925536069046814, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 0.5488766038469928, 1.591235279671692, 0, 2300, 1, 6, 10.01, 0.01]
  - [24, 10, 0.5006641162106154, 1.5457241096856822, 0, 2400, 2, 6, 10, 0]
  - [25, 10, 0.48742849308249553, 1.6723149729263018, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 0.5626906591221889, 2.0399613885411814, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 0.469904636213591, 1.6110934661480163, 0, 2700, 2, 6, 10.01, 0.01]
  - [28, 10, 0.30452668485525475, 1.1369192340010696, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 0.2052072286913945, 1.0778207433362712, 0, 2900, 2, 6, 10, 0]
  - [30, 10, 0.3592553075154026, 1.5384341402005586, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 0.31525071212329836, 1.1978347562147051, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 0.5977362417843242, 1.7196097627810678, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 0.58229044198141, 1.5212073028393003, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 0.5762772687607419, 1.5326416855793632, 0, 3400, 2, 6, 10, 0]
  - [35, 10, 0.3831544001919908, 1.3060625315344025, 0, 3500, 2, 6, 10, 0]
  - [36, 10, 0.5750065318939706, 1.8882858464541736, 0, 3600, 1, 6, 10.01, 0.01]
  - [37, 10, 0.46868587864884176, 1.3370303417333835, 0, 3700, 1, 6, 10.09, 0.07]
  - [38, 10, 0.7181234885445739, 1.8616240226758862, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 0.5033505105795784, 1.7450896814516055, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 0.6437490390103049, 1.845338931914894, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 0.794927835779053, 1.8218623575149047, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 0.8031888966418171, 2.057525584292489, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 0.549591523653217, 1.6532636325393326, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 0.4116592411032105, 1.3921472613302448, 0, 4400, 1, 6, 10.01, 0.01]
  - [45, 10, 0.5599682232879162, 1.813912540861886, 0, 4500, 1, 6, 10.07, 0.07]
  - [46, 10, 0.7130254776383347, 1.8199981310630333, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 1.0244869304051647, 2.3408822393985567, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 0.8577869502481796, 2.090958720722075, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 0.437183363480708, 1.3381521578828801, 0, 4900, 1, 6, 10.01, 0.01]
  - [50, 10, 0.7539081367635141, 1.6216711574136076, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 0.4847941408326253, 1.5211907020446331, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 0.7371467630629153, 1.9437870068660457, 0, 5200, 2, 6, 10, 0]
  - [53, 10, 0.6510292710129151, 1.6966166303165071, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 0.6147078936905064, 1.5901681124754559, 0, 5400, 1, 6, 10, 0]
  - [55, 10, 0.5528195055178561, 1.6568263203386326, 0, 5500, 3, 6, 10, 0]
  - [56, 10, 0.5905545018281128, 1.6427755010379443, 0, 5600, 2, 6, 10, 0]
  - [57, 10, 0.6763965496512163, 2.1233820197435125, 0, 5700, 1, 6, 10.01, 0.01]
  - [58, 10, 0.5143329751389824, 1.612391866260913, 0, 5800, 1, 6, 10.01, 0.01]
  - [59, 10, 0.6302358397821266, 1.8126870714849743, 0, 5900, 1, 6, 10, 0]
  - [60, 10, 0.6442385784500807, 1.8478605050538144, 0, 6000, 1, 6, 10, 0]
  - [61, 10, 0.920742022813474, 2.3722040187944735, 0, 6100, 1, 6, 10, 0]
  - [62, 10, 0.6598216285117268, 1.960114322476664, 0, 6200, 1, 6, 10, 0]
  - [63, 10, 0.46761343599902283, 1.4695046054118175, 0, 6300, 2, 6, 10, 0]
  - [64, 10, 0.463322658826551, 1.5332333300163308, 0, 6400, 1, 6, 10, 0]
  - [65, 10, 0.5942466795576677, 1.6303325768487118, 0, 6500, 1, 6, 10, 0]
  - [66, 10, 0.710252750300959, 1.864030828191633, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 0.4688607217144328, 1.3836852631390109, 0, 6700, 1, 6, 10, 0]
  - [68, 10, 0.3274752046653853, 1.1120179898666502, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 0.4034402170526446, 1.59778227482356, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 0.4753329916598576, 1.7947346059976368, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 0.7636025771060087, 2.235493808771535, 0, 7100, 1, 6, 10.01, 0.01]
  - [72, 10, 0.5764812928619106, 1.8291409860683485, 0, 7200, 1, 6, 10, 0]
  - [73, 10, 0.5946970941458234, 1.719964112282299, 0, 7300, 1, 6, 10, 0]
  - [74, 10, 0.5732409922607288, 1.6500925502981145, 0, 7400, 1, 6, 10, 0]
  - [75, 10, 0.47014800228071435, 1.5451808485074496, 0, 7500, 1, 6, 10, 0]
  - [76, 10, 0.7097341679689567, 1.787285730869846, 0, 7600, 1, 6, 10, 0]
  - [77, 10, 0.858024622161752, 1.8477889608381257, 0, 7700, 2, 6, 10.01, 0.01]
  - [78, 10, 0.6210202299471503, 1.5466354794194557, 0, 7800, 1, 6, 10, 0]
  - [79, 10, 0.5838202770292351, 1.4649975942997422, 0, 7900, 1, 6, 10, 0]
  - [80, 10, 0.5642920626069934, 1.525974556833142, 0, 8000, 1, 6, 10, 0]
  - [81, 10, 0.53304433851973, 1.4048894023342766, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 0.7278756674345069, 1.6478008196135758, 0, 8200, 1, 6, 10, 0]
  - [83, 10, 0.6951394551060726, 1.6667881749879354, 0, 8300, 1, 6, 10, 0]
  - [84, 10, 0.8109360633672548, 1.7527904892435606, 0, 8400, 1, 6, 10.01, 0.01]
  - [85, 10, 0.6457515819656672, 1.5166886761047726, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 0.8994693290358797, 1.728226921952196, 0, 8600, 2, 6, 10, 0]
  - [87, 10, 0.8186995690466091, 1.8048292862914526, 0, 8700, 2, 6, 10, 0]
  - [88, 10, 0.824068732180286, 1.8468895677454629, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 0.3786073726867027, 1.284743267340177, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 0.8822502099987101, 1.9664575587104363, 0, 9000, 2, 6, 10, 0]
  - [91, 10, 0.6580273359643036, 1.539288922430711, 0, 9100, 2, 6, 10, 0]
  - [92, 10, 0.6426645330503482, 1.679522514378403, 0, 9200, 2, 6, 10, 0]
  - [93, 10, 0.8129308032615625, 1.7019080990544313, 0, 9300, 3, 6, 10, 0]
  - [94, 10, 1.2346022807330057, 2.61417718971594, 0, 9400, 1, 6, 10, 0]
  - [95, 10, 0.6525987403491073, 1.7462197761644527, 0, 9500, 2, 6, 10, 0]
  - [96, 10, 0.8043937452406373, 2.1985507488071887, 0, 9600, 2, 6, 10, 0]
  - [97, 10, 0.7878455023270154, 2.0439547351931644, 0, 9700, 1, 6, 10, 0]
  - [98, 10, 0.5323174750971161, 1.6496463109052761, 0, 9800, 1, 6, 10, 0]
# checksum fnv1a64 082bf00688f35d20
