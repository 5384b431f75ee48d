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

rng: 10810892251201428735 13884290653110339473 8908701966226163412 4275864712003036069 15339342669544896171 8265101605998178027 6525300012803917218 10448909953169777812 15936166924992746126 17448529849015166909 811006317765270725 304724885226462576 2244813565857549137 17376935393534176188 7409808456047899218 18249294195859125624 8472318090371999433 15654198970105336098 7321627364075234710 462323391408461269 454889643168661671 535940254585634958 10072864708072564221 6932394057153099485 5106084635725866378 10943548445090783803 6183093151732458801 17427645172142543524 14532628597262695694 15336251257771018083 175590944970410633 11788842553604235430 8562027164012009274 11440957080457891736 1308716479878221593 3777145319976120992 9440900538012063904 69246465909594582 18233051246140145458 10853799454204966428 16444331852868236281 17493708316939852554 4672314138416740000 9897684395498651085 13767519033304567441 4111534733638982289 12047435723113874009 399238138877731131 7853285027340500163 4287727677311899860 4726939876318506458 15325978351479676154 6863315847381162732 4730563480850293617 13200724484509844496 9514661364149050376 10058354018327742440 12277635515151791075 11383825681806434652 13008769086515750324 6596501656278318985 9918640663917466596 6067003318884692035 11253682632466799632 17221054281909969739 1475472087222044514 13925123104365642751 17770135726820405973 9825803414095194439 11366528532141454346 8154342499050821526 12911189917159498947 14809210819230318052 16069766179251214081 11660101250396002026 17506616897532848221 13932914117044457112 4729638168158536054 8342235538160531432 4234727037931340573 15846318571815904991 16629939501555033527 2376356991841255274 9212604273151315067 13300131259020916030 4166100325339798745 807372294679581818 14016365717727316607 2190733965953830486 3159314549554610508 5120196867503291488 10603068412976026546 11551663733147406712 5092855927422086715 16614896115015198561 12327105021146212337 18089705315421178937 3943448234175202167 1481498637954791131 11144865908616457599 857295640178879699 12799379909521845246 9779872090762700654 10082525618057108286 14035941112229722510 3228953403777043501 16450811945207675387 15087592438420451606 10354402430244655206 8304026507911124903 2316358990939110562 5983542685753622183 16044494073274046784 7543792802170289451 14434784262026197006 15490090422100546085 14132623428041295629 4001402995238979912 6193082332215666685 7751446730719764845 15051105903903035357 15179383471433256527 10403645753285002279 367123817669367123 1397126756407081506 2591090797838475233 2004659323522268162 9082139674742413191 10979281749328464063 14525471956612050076 15591733860561316650 17049295449481752666 11543488262473341542 4437659277244987357 12094114512703943077 15567873362207613524 8362897302692362157 14160127903841598238 5375050425205918468 15693637559154347855 4913354001366595298 10011484871315589567 11276962126625625588 8176842524291331062 10830415674415146331 8131741940071185500 13280626567964477780 4496253371660142426 5879653582012298493 17521480969019085960 6678086021025260733 4068632755226805005 1586935382090903704 3157011738500167353 2087480320505223704 8950425511946037515 1803360045207840714 10887933520073330016 6654137858869601621 3168625999761258586 11976302742387870895 4807622014035972351 2629674356825390534 8886893021604329773 9323267323238406982 8392524442006566427 17487752443518144893 16481010045450747583 12167904212790584703 11521082382707775258 12457516212074834661 8715106269285035805 14259413164202114742 17267969553949970197 1474180000009881293 15743950609099969447 8190601407258043749 8217273619970638939 8327510423565593729 15709405339471301815 7057513857783172390 16637899797724575379 17958257277491966691 17007446017260929336 679167925039024297 16094962471636407001 726195558668274824 17922541062674796948 4553883637684052066 3613983920209357505 4989238041001899165 7029013929237465242 2595098883853918159 10995111101699338582 4608577503235574589 17820714542625188710 2744630727659679996 13129039030262679695 14528805770877073976 2709546219286645814 15399881070711720734 9791708657539414337 11936574230065266005 7295414633781857250 18070542525891416358 3126960543044390025 5537128869221985949 603920461690181060 16149159276682872924 8171415491189683852 6321312359816992947 2938313576363092065 2959817082890474189 8489155733165075695 6024990529830781522 4507407140780791400 12359396116810276967 565487979203721864 11268988377510298183 467409059441508794 4787276684342913613 14189730993828629463 14696213642738561860 1349048133221781198 12490296385006983717 9934646273852589077 10409302606036676794 17494720901104048739 12978886860963159248 12742702358858909810 1602729057098775162 5721926152628503025 17669191286655986329 11108566316238256473 11011589385730970048 13011693091126285226 15548584734126382364 9758434564145357724 7692919665043696935 1452844952673076985 9510851177094443150 18226466416088716331 9150634815217754926 13773032702006643144 7096781487480783890 6708933684628795651 6787518778496624545 7135301407138205301 5373060687282061521 14330120780508225554 3577248945102737292 6215646266468739276 7109181452841518508 5135626880377560202 3397592074225988205 1015083233898714617 9381376882918339809 15616253516327847583 9228648980140030868 15994229306282382114 17158214727698290218 4620360490717004673 12435659967006437939 6898649782391281576 10457686885511964898 8207245077226207640 17707875835619291062 4367199460990824566 11147326607141897210 14841732723515121493 8611870952171458041 10222746016966398169 3435788019301049778 15026028420458614818 577053913102601298 5294278771275244150 11017659795162078124 8301303250984805827 16266323690780597020 1212137787802708407 12823747592199095230 13264651191765460398 13382043231099042706 1383925437354517263 13608297995619731403 2378848455591344 18320442016663489771 3410805270834886406 17787058060957333423 4300645580479626842 4740286515962087982 14830682792248084167 9663351222414271737 6745048860503995648 13307854008486348457 17562986698791948983 13394468660974074370 16042139734855830471 17695688946924748904 15490818700422993769 10113469106872386895 4083068183777337328 14549021057420653997 16747286564584392299 4825972559123344054 10656063234262915871 12842840016004315840 18296951301120335062 1480139634345207097 17799918809649257104 17506395447669759620 9264403642611670685 147
next_genome_id: 10100
next_species_id: 161
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 13, 28], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 5, 21], [10, 6, 23], [11, 7, 25], [12, 8, 27], [13, 8, 29]]
  splits: [[0, 8, 13], [1, 6, 10], [2, 5, 9], [3, 7, 11], [3, 8, 12]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1469405625612261, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2636505655328426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.28208849658788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3090934184213149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9499901637424802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5881146825431107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8148528257344467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4743006233195652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8343979372083454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6535411075979288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4009639600295161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4209501093385561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.668662291262224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4379827758993282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.516958058677452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.006632100448942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2636505655328426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.834772074860711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4200999936269456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4444243265108296, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.568180031981184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1143169147601308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6435673493619459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4977072076094932, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2092168653449624, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3891325786794454, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.118359478666719, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4009639600295161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09756698712283113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2526241836564873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08998119974578134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07227172625822065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.514482243930567, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1469405625612261, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0254923051663392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1752872417918343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0821335713266268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4986704278729719, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3775758106520335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08634432690013899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9805129780422552, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3094538074058486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.305611413791587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4812735705381709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.668662291262224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3443646786933208, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.388517571178025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.702382880749889, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19787262667873057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2889215737081883, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.962710578043251, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7984460442897862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4651457856712153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7224753018506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.238741788129386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9613751863772524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4009639600295161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.668662291262224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5040600300690774, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5935990355253701, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.388517571178025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8618987211648754, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.02160318281512645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2205804074110174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8076371687476617, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1843900855447216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0667480238800788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5560308328601404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1882039121151127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7630064058928396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.117873346500544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6035923962361825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3952779809032757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.583469724329646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4009639600295161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6979845772498026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8605135013095673, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3158907596863677, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1931364678967697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7087828882855334, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5446032518406632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2636505655328426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.920170408653716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3090934184213149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0821335713266268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.962710578043251, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1143169147601308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5409135557257094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4743006233195652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8189786328314017, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9824430220212031, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.3365804905949634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3972478353703904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7478359010667859, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6942004198724303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8487261692746556, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4379827758993282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.388517571178025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1892383324317723, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6372618981517872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.218102504566848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3626419835666712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5519358672707039, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4566540748589736, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.320154394970835, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5311012402573865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9805129780422552, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3111326747314827, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.305611413791587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.668662291262224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4379827758993282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.26723933495138, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7194225940394523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01606008637415328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4694743212975465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8289801534513326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7399379539324884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.457655851462194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.022774532403609, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.920301232588647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.20518575442038767, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.305611413791587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3384979836988975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.668662291262224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5935990355253701, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0782960955082963, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8618987211648754, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4832080535718233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1469405625612261, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5043287285426113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07680919530540331, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6878384691232776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445665260428065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1143169147601308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8148528257344467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4743006233195652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9805129780422552, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6535411075979288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3369586762029969, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4209501093385561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.146951023674793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6651086285616492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7265542085093935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6385932654868149, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3370205458545681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.87072083581138, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6375593947501481, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.834772074860711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.159618104832587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4927871404610383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7062437126969013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5409135557257094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4743006233195652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6035923962361825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9824430220212031, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.166990469347256, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4009639600295161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.223716959452496, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8592550534640007, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12336146272990256, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48745103105884696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2636505655328426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.218102504566848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4740386255196768, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3223667745959111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3014186260620677, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0641892009249143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8938994657628105, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6035923962361825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3111326747314827, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.9559779147205667, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.305611413791587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.183360708767202, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.514482243930567, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43700755526196594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2205804074110174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2636505655328426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.030079436626613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8727433633657815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5881146825431107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.217507607566622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3769801619727176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8343979372083454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6535411075979288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4009639600295161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4209501093385561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.668662291262224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.363792222864031, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0767222709099418, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.514482243930567, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8631984012000584, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1902403013426062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.687813355104328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3186027818057602, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8669555430866452, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24097546980250673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21058723104058563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6762589909073862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.136894077902112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0989434532462883, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.638888863290288, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3152359844686692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5352773695553574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0083141606808708, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7531827016461826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.216464667171121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32002093704610113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.439334154871576, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.518301266555721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2652963830967208, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1916782849850225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17101860748917064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.773860291869053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13291839018481522, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9478460242550457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24097546980250673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21058723104058563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4926418715608394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.136894077902112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23842493332879122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.638888863290288, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3152359844686692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5352773695553574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5483219633106997, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3026296099175186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.216464667171121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33362293968446466, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1577379733934381, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.518301266555721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2652963830967208, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1902403013426062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37497959255564306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.687813355104328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9708432599521715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1602754501403834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7895165640625664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21058723104058563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6762589909073862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.136894077902112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5433242948632588, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.638888863290288, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3152359844686692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5352773695553574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0083141606808708, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7531827016461826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.216464667171121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1383893846718754, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1577379733934381, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.28140581401846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2652963830967208, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1902403013426062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9214323007226459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.773860291869053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3186027818057602, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1602754501403834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7895165640625664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21058723104058563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6762589909073862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.823622522189744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5433242948632588, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.638888863290288, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3152359844686692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0286063967599421, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0083141606808708, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7531827016461826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.216464667171121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.43946082922975854, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1577379733934381, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7523188049613199, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2652963830967208, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5836513372603593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4124423861756098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.687813355104328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9078371538920518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1602754501403834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02281580181727816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21058723104058563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6762589909073862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.136894077902112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5433242948632588, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9641338866769673, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32786754056941225, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5352773695553574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4971417646031769, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.902099961210577, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.216464667171121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04490295218361917, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.439334154871576, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.518301266555721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8566181754380362, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1902403013426062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17101860748917064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.687813355104328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3186027818057602, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7302833415363663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7895165640625664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21058723104058563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6762589909073862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.136894077902112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1296722397238823, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9641338866769673, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3152359844686692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5352773695553574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0083141606808708, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7531827016461826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3062977426544427, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32002093704610113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.439334154871576, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.518301266555721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.011784826667386, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1902403013426062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.687813355104328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3186027818057602, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8669555430866452, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24097546980250673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21058723104058563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6762589909073862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.136894077902112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.662971180929459, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.677410028024775, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3152359844686692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5352773695553574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4644049194601714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7531827016461826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.216464667171121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36031962064986117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7524695476775707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.518301266555721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4270499028445713, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1902403013426062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6435806573328275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.773860291869053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3186027818057602, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0529207966979635, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24097546980250673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21058723104058563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6762589909073862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.136894077902112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8674052510949049, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8403987990343524, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3152359844686692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5352773695553574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12635438255140763, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7531827016461826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.216464667171121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32002093704610113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.439334154871576, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.518301266555721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5697536161720143, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5081718167399374, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42726053030355615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.871290370995801, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3186027818057602, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8669555430866452, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13560345177108696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21058723104058563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6762589909073862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5716090624128394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5433242948632588, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9641338866769673, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3152359844686692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.046281367054999356, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5483219633106997, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7531827016461826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.216464667171121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32002093704610113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.553479284462962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.667004747061249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4997591283424798, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1902403013426062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.773860291869053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3186027818057602, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8669555430866452, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3850712355028275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21058723104058563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6762589909073862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.136894077902112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5433242948632588, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.638888863290288, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3152359844686692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42364860931410364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2232742681766449, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7531827016461826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.216464667171121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.431122811326508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3388142603928259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.518301266555721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2652963830967208, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11465933241029674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.359351236933541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9698295612432208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6404871256598788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6692359367383514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1708005968349116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5758810735984046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13629614583797967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.314021870672716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.482608962657734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22920749154190478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.473660840045193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0880049464548884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7183902944833136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.66193009968965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6556190293158857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.340780115331109, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3882090570401324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4353204127740231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6692359367383514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8231354387692064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5878285288186724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7300543729109936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7890898312432477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.589644824102801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.06709190175117441, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.516149797460022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.331301584553541, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2758262156987321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.900133754187844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4341877717322453, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11465933241029674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.359351236933541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9305976405025895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7566414166379809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6692359367383514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1708005968349116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5758810735984046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7300543729109936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.314021870672716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.589644824102801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24634380479091839, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.473660840045193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30352392884989643, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8026019522347736, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0002776405554235, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.443341924225999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11465933241029674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.359351236933541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06510824242710567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6404871256598788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6692359367383514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4419734203549934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.682961043386383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45186098117113016, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.314021870672716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.063051707984167, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22920749154190478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.22247107957327, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0880049464548884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7635862584980644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.66193009968965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5942307999558964, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7594912212798615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.372866515030648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9305976405025895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7566414166379809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6692359367383514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37228227249745655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8532349748782315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7300543729109936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7890898312432477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.589644824102801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5115659161539441, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.516149797460022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5256952323365346, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2758262156987321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.900133754187844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.948418881464573, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7226116251177912, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.051659466156065, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.518131522859358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9698295612432208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6404871256598788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.240064884781929, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1708005968349116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8305683561817108, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13629614583797967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.314021870672716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.123528872815536, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.010042507358802744, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22920749154190478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.473660840045193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5714584681259383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.219335052496386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.142431484648469, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9771554719346498, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4141421491217883, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.372866515030648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9698295612432208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7566414166379809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6692359367383514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5715795323741365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.68676197629183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13629614583797967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.314021870672716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8347091600948902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.042480720773516556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22920749154190478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.638387031124923, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8105040639388472, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0880049464548884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08665599015692854, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7183902944833136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4341877717322453, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9408839105852506, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.039388741708335256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2359734506180673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08982428550727728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24836329396221724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6138265299417244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0053168354801025886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4797921439045636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35610231563377154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9060964630233825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4561331270695548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04858008281817133, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20951207313610637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9918320405106205, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7984634435947529, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4776216421681645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2407047108751021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09298806332136146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21183628934475762, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8605214817647446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2059381820438153, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.039388741708335256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2359734506180673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.039306498817467755, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21121984429735619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6138265299417244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0053168354801025886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0138087993446245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35610231563377154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17716591540676313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4561331270695548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11490567848532957, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.021709712175870477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7689856013914597, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7984634435947529, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3589843711237602, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9246895864365897, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40628984058414314, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9823458427533396, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.02100648211525276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7607605027010838, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.018366709837816846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2359734506180673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08982428550727728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0909671301201665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6138265299417244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5434963109269273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7158483457888257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35610231563377154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9060964630233825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4561331270695548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.433801834988873, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.021709712175870477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9918320405106205, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7984634435947529, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2992620782033564, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2407047108751021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09298806332136146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21183628934475762, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8605214817647446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2059381820438153, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.039388741708335256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.841967372098179, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7724881059402596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22592432171911525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16330833831363556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5193814334708745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7158483457888257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35610231563377154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17716591540676313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4561331270695548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11490567848532957, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.021709712175870477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7689856013914597, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3159184257342735, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3589843711237602, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.468672793819949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40628984058414314, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21568973405180844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.36376056792947575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7607605027010838, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23109707252807918, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2359734506180673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08982428550727728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05383934784135114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16330833831363556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.108202017417677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7158483457888257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26380760616510646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17716591540676313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4561331270695548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04427540602469729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.23151610041502318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9918320405106205, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0604812474407457, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18667668891641087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2407047108751021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.81819654605371, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8108872137689354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06318888067128414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0169639397917503, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.039388741708335256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3327601466205685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08982428550727728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24836329396221724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16330833831363556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0053168354801025886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4797921439045636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35610231563377154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17716591540676313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4561331270695548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11490567848532957, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20951207313610637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9918320405106205, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7211955232694321, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3620430868077396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2407047108751021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09298806332136146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21183628934475762, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06318888067128414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2059381820438153, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.706112778869223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10612739446423203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.288926310612582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.446674956250073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0928711994772247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3402621574555402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9820364237677117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8200278857907173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2523317978021757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8561737791268322, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.41496726779191, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2671729397283404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2704322215689414, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9967567557287889, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7745557302559026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9368330051587266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8657370224081374, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.514482243930567, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.706112778869223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10612739446423203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.288926310612582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.446674956250073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4554549068595457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3402621574555402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1068500946846023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8200278857907173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9571047260018828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5301698407868594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.41496726779191, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2671729397283404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2704322215689414, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9967567557287889, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1011835254148332, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7745557302559026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37799773032382844, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8657370224081374, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.514482243930567, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.45479680694958, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8376502362201421, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35122394755872166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6876695814741045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8464568605389275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0928711994772247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0430474131028804, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4735174685758428, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09349371531540451, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7837189511039317, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7752620002224057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.41496726779191, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2671729397283404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2704322215689414, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9967567557287889, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0917766222541143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7745557302559026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.047878092691864, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8657370224081374, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0701603858532764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.481359715809252, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7241772196276484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29107490164565586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4957739913550998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.693464923425634, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4778398098735614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0430474131028804, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4735174685758428, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8200278857907173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5524440692256343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7752620002224057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8089809825754255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6535411075979288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2704322215689414, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5133080585239922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.443193274297104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7745557302559026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9368330051587266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8079118038009503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7131554825543378, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7241772196276484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29107490164565586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0682500408645907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8464568605389275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0776149857720871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0430474131028804, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4735174685758428, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8200278857907173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5524440692256343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7752620002224057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2075281497506125, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6535411075979288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.110693324692652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5133080585239922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8201045496863884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7745557302559026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9368330051587266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04983097777383627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7131554825543378, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9809587127203845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0229250127220406, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6876695814741045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.475771281455686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0776149857720871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0430474131028804, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2771513787748512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.865413248713804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2301528146627756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8561737791268322, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.41496726779191, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2671729397283404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2704322215689414, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.549129371253089, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8201045496863884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7745557302559026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9368330051587266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8542204113034819, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04983097777383627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4964474010911903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7989820405050492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5442629705595496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.28208849658788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3090934184213149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4260095381071842, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9499901637424802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5734614256272028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7326141216109416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48501611785289084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.22085895736444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6777086939822987, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8925016784253597, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8497157401755593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4209501093385561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.240321064155133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5013509495820527, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9708161875040693, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28579736507331976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.514393467098077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6510276671619133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1882039121151127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0337063267786815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6672921922353656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21031097828972478, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8654581355066575, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.141606122290246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1437358543864058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5253765546861042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6650112036917579, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7177287409008946, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.26189413520692634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6739769754096763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9547319295129266, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5834085209508828, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19022986023973848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6510276671619133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9717316485100157, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8158547360700552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6672921922353656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6035923962361825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9613751863772524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.522504758165225, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1437358543864058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0284713342342418, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8754057707705936, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.26189413520692634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07245753893181828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5566310769869542, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16130902428945526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09447214946220317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7098240078709097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1882039121151127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.23685117249554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6815934899735177, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6035923962361825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34876929881678875, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.141606122290246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1437358543864058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8605135013095673, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.791856357533559, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.26189413520692634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6739769754096763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5566310769869542, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8682422817072297, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08805507157893244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2972434976853795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6718021444119231, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1882039121151127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.605145561474125, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6672921922353656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6035923962361825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9613751863772524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.645321199148759, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25595634112379495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.611815234891817, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9591545241645563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.26189413520692634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6739769754096763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1065012830974537, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28579736507331976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633905799777259, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6510276671619133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1882039121151127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0337063267786815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6672921922353656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6035923962361825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9613751863772524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.141606122290246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1437358543864058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8605135013095673, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.822532373223155, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.26189413520692634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6739769754096763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5566310769869542, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28579736507331976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6510276671619133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1882039121151127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0337063267786815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6672921922353656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6035923962361825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9613751863772524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.572651440832329, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1437358543864058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8605135013095673, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9591545241645563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9735374415132518, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6739769754096763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5566310769869542, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28579736507331976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7091254574411483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6510276671619133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0464566834034699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1882039121151127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0337063267786815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6651344601840643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6035923962361825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9613751863772524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.214524136067297, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1437358543864058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1640543115278248, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9591545241645563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.26189413520692634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6739769754096763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2734085793821852, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38544102888976195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.45069543887916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6510276671619133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1937294417108613, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1882039121151127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0337063267786815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.611747382530731, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6035923962361825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5683528131517432, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.141606122290246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1437358543864058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.182186302287545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8605135013095673, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9591545241645563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.26189413520692634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6427570205325501, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5566310769869542, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.17553087992807048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633606694027548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7099873533365341, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6510276671619133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7555946316834787, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.72633178336958, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1882039121151127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3883291276969563, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6672921922353656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6035923962361825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9613751863772524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.141606122290246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7207027718072895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7251443109438356, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6347530979168101, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9591545241645563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.26189413520692634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6739769754096763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.905915106238799, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28579736507331976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14267625751571278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8209355645525127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6510276671619133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9274520742626466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0122922509442693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0337063267786815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6672921922353656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0345480429774707, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9613751863772524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.141606122290246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1437358543864058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8605135013095673, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9591545241645563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.26189413520692634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6739769754096763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5126224287302996, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28579736507331976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6510276671619133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3620911389286157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1882039121151127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0337063267786815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6672921922353656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6035923962361825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9613751863772524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.141606122290246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1437358543864058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0696506468530824, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9591545241645563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.26189413520692634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6739769754096763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5566310769869542, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3354089044824131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.670014223193389, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0472567744271142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1882039121151127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.197450186182428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6672921922353656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6035923962361825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0620981558872629, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.141606122290246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1437358543864058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6072876260676, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9591545241645563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.26189413520692634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6739769754096763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5566310769869542, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25653276667001457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.834772074860711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6212682156832485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1026033070871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7369856900676955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.966931610572692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6672921922353656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.22085895736444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3032828824941427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.583469724329646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0832888916403058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23459495619886261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.668662291262224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4168891314660015, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15073425482909109, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2744406069306329, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6662686130674635, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5795421833884677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.828440518729803, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6212682156832485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4611116994405426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1602613391360537, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32231330801097485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.14081749723307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7437199750114543, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.22085895736444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3032828824941427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.583469724329646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8497157401755593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23459495619886261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.668662291262224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2880763962831299, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15073425482909109, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.388517571178025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27807491503773796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25653276667001457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.834772074860711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6212682156832485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.960382946624473, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5699110911445594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.302511395895751, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23371207904413582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.4971647264321675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3032828824941427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.049846588102869, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8497157401755593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23459495619886261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.321370583557453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5015665718457978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39499158945748636, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.388517571178025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8821186977969011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.834772074860711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6212682156832485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1026033070871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6830580148746714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0337063267786815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6672921922353656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.22085895736444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3032828824941427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.274109843458612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8497157401755593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23459495619886261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.668662291262224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1386184519022935, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15073425482909109, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.388517571178025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.158652186744536, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09391708832916229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25653276667001457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7224461631730588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6212682156832485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1026033070871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6830580148746714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.17747940957569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6672921922353656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8293520899236744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3032828824941427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.229699398951586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.805739063768061, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23459495619886261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.21535385011149, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5015665718457978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27618430185964593, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.388517571178025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26384439808847704, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.470867614344582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2649925273452667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7380590845443833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2686519510645051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1026033070871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0542110337303034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0337063267786815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6672921922353656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.22085895736444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.412747198825543, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.583469724329646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8497157401755593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6354286666333496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.898633069222791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5015665718457978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15073425482909109, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.388517571178025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2398422716865123, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3900558872832691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25653276667001457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.834772074860711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3430768566946947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6082839480397457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.512898269482136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6830580148746714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0337063267786815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.299688851764933, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1886480968887017, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3032828824941427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.8174083267556846, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8497157401755593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23459495619886261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.668662291262224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5015665718457978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15073425482909109, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.388517571178025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21410747662912222, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.834772074860711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6212682156832485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1026033070871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6830580148746714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24575987317940773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6672921922353656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.22085895736444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3032828824941427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.6480527342678153, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7180628936964616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23459495619886261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6205599558119899, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5015665718457978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15073425482909109, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.388517571178025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.147979858836361, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8390982357991139, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25653276667001457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.397917966994431, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2664043689990796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5651471937021122, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6830580148746714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0337063267786815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6672921922353656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.22085895736444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3044865851079834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.583469724329646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8497157401755593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36532443473586446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.668662291262224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0041555171994734, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15073425482909109, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.388517571178025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6179060604687399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5340401029357917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.834772074860711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7423249366492143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5706707388867285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.387655598133601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4636832976278511, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29356159387146286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.2406852256043877, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6535411075979288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8497157401755593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34234180929590646, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7508343443994505, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4291997018072581, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.516958058677452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03714018907013117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6179060604687399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0416573045113537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.007785378530537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7423249366492143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7639373396249953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.387655598133601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5881146825431107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29356159387146286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.0995009002563627, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0060967010642157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8497157401755593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5259044828513457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2443530399226166, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0021168681560264, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.516958058677452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19839935606204662, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48889937378612724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0416573045113537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.834772074860711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.283896351437779, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7639373396249953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.648938332992687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5881146825431107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29356159387146286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.6726152610689495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6535411075979288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8497157401755593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5259044828513457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.0004841962003086, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2158100848793682, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0697501292265637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6179060604687399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0416573045113537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.834772074860711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7423249366492143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7639373396249953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.387655598133601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5881146825431107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0469145032043583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29356159387146286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.505105762023446, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15296132344802316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9313595099828614, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5259044828513457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2443530399226166, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7224434940091933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.516958058677452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6179060604687399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6639914332353021, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8242154601192249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3138965247309916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7639373396249953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3717640205856054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6224449941907088, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29356159387146286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.6726152610689495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6535411075979288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8497157401755593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5259044828513457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2443530399226166, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7228917869568847, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2158100848793682, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13043209440661108, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.047382723144368866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9320061857103901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9305976405025895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.251463088286342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7159188023628007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5715795323741365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2042416965122833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.468488712495811, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7890898312432477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.672600978102132, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24634380479091839, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.516149797460022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0880049464548884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3258233471107772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9143293806088942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6929810730018333, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7990357641540535, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.169708769748009, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.290192924748331, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7566414166379809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6692359367383514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5715795323741365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2042416965122833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47171960109180433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7890898312432477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.316325893188695, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24634380479091839, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.516149797460022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5882916917076247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7183902944833136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3220296210098055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6929810730018333, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5359118306745436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.169708769748009, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9305976405025895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7566414166379809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6692359367383514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5715795323741365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2042416965122833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2313011372727656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7890898312432477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.039058023395111885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24634380479091839, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.516149797460022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0880049464548884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7183902944833136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.66193009968965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6929810730018333, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0971459937932182, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.169708769748009, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3348143038084694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7566414166379809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4706592865226553, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5715795323741365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2042416965122833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8243415575803963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7890898312432477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.672600978102132, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24634380479091839, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.4734231975176435, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6137661833878434, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03487452135201563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7183902944833136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.66193009968965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1664406604229257, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6114175141970558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8676369231751218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9305976405025895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9933425643744345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.287110207224468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5715795323741365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1360958137337958, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5754875961563222, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7890898312432477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.672600978102132, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3179878257304577, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.843362847258951, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0880049464548884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2977371160371649, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.66193009968965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6929810730018333, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5359118306745436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.169708769748009, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.066520359581628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1754440743277152, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6692359367383514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5715795323741365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2042416965122833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9917640612289713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7890898312432477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.672600978102132, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24634380479091839, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.667950651935652, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5925726211973683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7183902944833136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.616403924671535, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6929810730018333, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5359118306745436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.784169003954903, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9305976405025895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7566414166379809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1334573514260926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4035743451459549, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4948195135780699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2313011372727656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7101641462599602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9377513034962472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13456007855693838, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24634380479091839, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3157025696826894, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0880049464548884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7183902944833136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.66193009968965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6929810730018333, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0623703104297078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.074046978325097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0317212978759245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5139838349552175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7717077399427232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.429537898637249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1511284645267496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2681842734059885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26445122667562804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.222417728089654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6398760997116262, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.820679317118793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.941158654679386, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40492644303541103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5813545594285857, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5726660300469704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3935104847601374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0317212978759245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5139838349552175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.565735396244605, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.895176386791923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1511284645267496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2681842734059885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26445122667562804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.222417728089654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9520723122326586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5598792074082364, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.442290370768903, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2252668381112577, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8918710804868675, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6606268082717632, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0623703104297078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8252253428870318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0317212978759245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5139838349552175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9036204575287035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5929194081834819, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1511284645267496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.246484704915345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2681842734059885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26445122667562804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.222417728089654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9520723122326586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.820679317118793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.941158654679386, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40492644303541103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2690795130384693, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8994367654338098, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.46547930761850204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5497121793017516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3935104847601374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.710749000601207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9526856690724965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4489135851239463, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.429537898637249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09857010144676143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2681842734059885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5445997915588483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.222417728089654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3415826829631372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2228531680994712, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.084339707531427, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9870024910140942, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2775591725847244, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2690795130384693, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10954176948234684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3935104847601374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.266610069559291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5139838349552175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7717077399427232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.429537898637249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1511284645267496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2681842734059885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26445122667562804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9248374266731041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6139786943507506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.820679317118793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.941158654679386, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40492644303541103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2690795130384693, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1690123789223865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9178001385044596, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3935104847601374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0317212978759245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5139838349552175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7717077399427232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.429537898637249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1511284645267496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2681842734059885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15910831641250234, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.222417728089654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9520723122326586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6060405919516465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6497961424620966, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40492644303541103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4406355578017924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20256184073513195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0623703104297078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.090821142804884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0317212978759245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.979094873239519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7717077399427232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.429537898637249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1511284645267496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2681842734059885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26445122667562804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.222417728089654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9520723122326586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.820679317118793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16807482897953507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6563844392955224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2690795130384693, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03703748707706542, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0623703104297078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3935104847601374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.113878684550149, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31421357037776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.337676671382552, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.429537898637249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5389313260178799, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.369472846870205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5367874163836601, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2681842734059885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26445122667562804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -5.23719349566878, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9520723122326586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.820679317118793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.941158654679386, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40492644303541103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2690795130384693, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5252388639197372, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0623703104297078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3935104847601374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0317212978759245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5139838349552175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7717077399427232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.429537898637249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5279573243288465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2681842734059885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.389301302972096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.222417728089654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9520723122326586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3913589734175806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.941158654679386, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2697420742539034, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2690795130384693, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0623703104297078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3935104847601374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0317212978759245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5139838349552175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2891483335909895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.429537898637249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1511284645267496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2681842734059885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.42252927127405315, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.222417728089654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9520723122326586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.820679317118793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0449114680603513, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40492644303541103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2690795130384693, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0623703104297078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.730859584312759, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0317212978759245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47072197721036, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7717077399427232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.429537898637249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1511284645267496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4678369766943478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2681842734059885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9030985768266755, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.222417728089654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9520723122326586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.820679317118793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.941158654679386, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.055201921708391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2690795130384693, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6025844643352223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.258378588055449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0317212978759245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0206589953383807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7717077399427232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.429537898637249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1984084445886212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2681842734059885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13131155888951992, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.9576359937376533, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9520723122326586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2187567328050786, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.820679317118793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.941158654679386, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09006618129600547, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2690795130384693, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0623703104297078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.95420181697356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9081399584984973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5139838349552175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7717077399427232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.429537898637249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18684715287334241, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2681842734059885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26445122667562804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.222417728089654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.121073943538724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.820679317118793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.941158654679386, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40492644303541103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2690795130384693, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.28459736533852764, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9476142026164368, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.846110462526969, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0317212978759245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5716517138163388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7717077399427232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.429537898637249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1511284645267496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2681842734059885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06474420582630641, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.222417728089654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9520723122326586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.43169777043195, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.846515644378663, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40492644303541103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.839803710372975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0623703104297078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5012954657925217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0317212978759245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5231930056806888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7717077399427232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.429537898637249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1511284645267496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.908069461850231, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2681842734059885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26445122667562804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.222417728089654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9520723122326586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.820679317118793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6555994465471642, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40492644303541103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1569576213656974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11954027538894113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0623703104297078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3935104847601374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9617892014333802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5139838349552175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7717077399427232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.429537898637249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1511284645267496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4672740754928637, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9208395818300108, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26445122667562804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.222417728089654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9520723122326586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.088768390690226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.166366933294933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40492644303541103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3407013491199169, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0623703104297078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3935104847601374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0317212978759245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3612915522809702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7717077399427232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.429537898637249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1511284645267496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2681842734059885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26445122667562804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6081223968119622, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9520723122326586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4792072007640362, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.941158654679386, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40492644303541103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2690795130384693, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1196017232465203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.657407800034435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.624841899613792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8802558965084306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04513747422166289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37628915132336693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6921633228552928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7790976931926892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8663022102818683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3109113170054716, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7880496966041952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4824973623967994, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.872768899842347, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11291951683458612, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19277066838608053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4340864249486063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07121498496587289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21183628934475762, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2023040660206408, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40205566505751145, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6945433032774713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.657407800034435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.624841899613792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3078128218724663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.481800475938709, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37628915132336693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11136070890249228, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22101163287176973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4736619080193535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8644459623134413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.009621146943272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7588319982131257, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.8707610233845755, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1457952437493341, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19277066838608053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6524636653915816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07121498496587289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4589078712526036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18467457237188611, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3679570174183693, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1196017232465203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.657407800034435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.624841899613792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06985900438111417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7399525417322297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7842360714982118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6921633228552928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2577919655863523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5680428981295355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4208670695437742, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7880496966041952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2449587681141312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.995894399764247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1457952437493341, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19277066838608053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8889523214784805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2944910033035708, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5759869404345744, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18467457237188611, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.019765391551731404, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28563972803111404, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8354960157505533, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.444914950526163, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3078128218724663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6094225510618921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.022887735181336133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6486223385999331, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2577919655863523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4736619080193535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4208670695437742, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7058204189086341, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0819178722484177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.7700278038771806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1457952437493341, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7205768562226607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6524636653915816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07121498496587289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5759869404345744, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4064548869046498, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40205566505751145, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5079292171828178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4845473551980954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.624841899613792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3078128218724663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6094225510618921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44484964484143064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6921633228552928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22101163287176973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4736619080193535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4208670695437742, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7880496966041952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7588319982131257, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.995894399764247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1457952437493341, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19277066838608053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6524636653915816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5679175492628995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25984521036590835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18467457237188611, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2350187434527573, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.333970691145582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.657407800034435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.624841899613792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3078128218724663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6094225510618921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37628915132336693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0188335257910222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22101163287176973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4736619080193535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2012394841049623, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7880496966041952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7588319982131257, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.267732279516798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5460505391028774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19277066838608053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9477791583795786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07121498496587289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5759869404345744, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8168443531098037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40205566505751145, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0837065606560345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4845473551980954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.624841899613792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5686862551760359, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0533457572476002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37628915132336693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6921633228552928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7790976931926892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6465602938927212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3109113170054716, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7880496966041952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2993164803284589, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.8707610233845755, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11291951683458612, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19277066838608053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6524636653915816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8034287127084517, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714026099762472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8168443531098037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40205566505751145, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.333970691145582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4845473551980954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.624841899613792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8802558965084306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04513747422166289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07296877445803779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6486223385999331, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22101163287176973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8663022102818683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3614354121380574, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7880496966041952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7588319982131257, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.8707610233845755, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11291951683458612, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19277066838608053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6524636653915816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07121498496587289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21183628934475762, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0415019482291543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40205566505751145, enabled: true}
species:
  - id: 113
    best_fitness: 10
    last_improved: 76
    created: 76
    members: [10000, 10001, 10002, 10003, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10041, 10056, 10063, 10064, 10065, 10066, 10067]
    representative:
      id: 9911
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.0290066492977321, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.6372618981517872, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.218102504566848, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3626419835666712, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3223667745959111, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.1143169147601308, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.1530435706749866, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.28808386660114, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.9805129780422552, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.3111326747314827, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.305611413791587, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.183360708767202, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6805931298095383, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7712182284716234, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 118
    best_fitness: 9.950580185588905
    last_improved: 99
    created: 80
    members: [10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021]
    representative:
      id: 9932
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7247249682485483, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4979043951671841, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.687813355104328, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.2829696847277043, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.023787581961360216, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7895165640625664, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.21058723104058563, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.6762589909073862, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.136894077902112, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5433242948632588, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.9641338866769673, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8819191292665217, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5352773695553574, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.07133299019609418, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.872471391447168, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.216464667171121, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.16558210183522132, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.3577751920713695, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.060107678803142, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6755669336146627, enabled: true}
  - id: 124
    best_fitness: 10
    last_improved: 93
    created: 84
    members: [10022, 10023, 10024, 10025, 10026, 10027, 10028, 10069, 10070, 10071, 10073]
    representative:
      id: 9940
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1646977379799754, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 5.359351236933541, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6779154860282564, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.015117036627094, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.6692359367383514, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.1708005968349116, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.5758810735984046, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.11533374833299757, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.346207580014963, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 4.7329490190107855, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.22920749154190478, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -4.473660840045193, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.4602547749667836, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.2843585524709953, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.41635275781157055, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.7183902944833136, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.374800223395637, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9429828233961345, enabled: true}
  - id: 126
    best_fitness: 10
    last_improved: 88
    created: 85
    members: [10004, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10057, 10058, 10059, 10060, 10061, 10062]
    representative:
      id: 9907
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.3917230303164985, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.2174676196896934, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.6212682156832485, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9276587883790944, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.0337063267786815, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.4743006233195652, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.8343979372083454, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9613751863772524, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.583469724329646, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.39974438030544407, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.11838540399772035, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.7712077513786593, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.3942580832182396, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4379827758993282, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.388517571178025, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.5056794454084559, enabled: true}
  - id: 132
    best_fitness: 10
    last_improved: 89
    created: 88
    members: [10029, 10030, 10031, 10032, 10033, 10034]
    representative:
      id: 9976
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.039388741708335256, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.2359734506180673, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3425833838275936, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.24836329396221724, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.34509851835320976, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.508559983677555, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.4797921439045636, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.35610231563377154, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.17716591540676313, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.4561331270695548, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6599101594309655, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.021709712175870477, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9918320405106205, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.3560323431347807, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.4776216421681645, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2407047108751021, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.09298806332136146, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9713419536172658, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8605214817647446, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.1865630109459977, enabled: true}
  - id: 151
    best_fitness: 8.594261325744753
    last_improved: 99
    created: 97
    members: [10035, 10036, 10037, 10038, 10039, 10040]
    representative:
      id: 9996
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7241772196276484, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.06931133799220734, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7268218762171703, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.8464568605389275, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.0776149857720871, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.3402621574555402, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9820364237677117, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0972044770080578, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2523317978021757, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7752620002224057, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.8029127641983982, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.2291109078253845, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.2704322215689414, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5133080585239922, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.3715456163976856, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9368330051587266, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5007913716788346, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.04983097777383627, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.2288024771710555, enabled: true}
  - id: 153
    best_fitness: 10
    last_improved: 99
    created: 99
    members: [10042]
    representative:
      id: 9903
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.28579736507331976, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.4159531926120048, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.010294300717208951, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.979941687702715, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.6510276671619133, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9686625889248065, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.6011734942750941, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.1882039121151127, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.0337063267786815, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.6672921922353656, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6035923962361825, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9613751863772524, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -4.141606122290246, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.1437358543864058, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.1278019983699819, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.8605135013095673, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.9591545241645563, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.26189413520692634, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6739769754096763, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.5566310769869542, enabled: true}
  - id: 156
    best_fitness: 2.1673589901138977
    last_improved: 99
    created: 99
    members: [10077]
    representative:
      id: 9922
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6179060604687399, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0416573045113537, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.834772074860711, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7423249366492143, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.7639373396249953, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.387655598133601, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5881146825431107, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.29356159387146286, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.6726152610689495, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6535411075979288, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.795270121141221, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8497157401755593, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5259044828513457, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.2443530399226166, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.6923138467419494, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.2158100848793682, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.516958058677452, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.8236622664748143, enabled: true}
  - id: 158
    best_fitness: 7.369492985460068
    last_improved: 99
    created: 99
    members: [10075, 10076, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091]
    representative:
      id: 9963
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.07385940277981584, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0623703104297078, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.3935104847601374, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.0317212978759245, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5139838349552175, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.7717077399427232, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.429537898637249, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.1511284645267496, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.3060993903081872, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.2041099789372234, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.2681842734059885, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.26445122667562804, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -4.222417728089654, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9520723122326586, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.1330026344586703, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.820679317118793, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.941158654679386, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.40492644303541103, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.2690795130384693, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7251901955292056, enabled: true}
  - id: 159
    best_fitness: 10
    last_improved: 99
    created: 99
    members: [10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9971
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.1196017232465203, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.059769871659028, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.624841899613792, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3078128218724663, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.04332498633564019, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.37628915132336693, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.2590364142097581, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6898899225492394, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8663022102818683, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.2649031536022937, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6753539263106234, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4824973623967994, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.872768899842347, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.11291951683458612, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.19277066838608053, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.4340864249486063, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.07121498496587289, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7392684156794949, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6028922869779736, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.40205566505751145, enabled: true}
  - id: 160
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10068, 10072, 10074]
    representative:
      id: 10068
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.047382723144368866, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9320061857103901, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9305976405025895, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.251463088286342, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.7159188023628007, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5715795323741365, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.2042416965122833, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.468488712495811, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.7890898312432477, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 4.672600978102132, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.051222754555396, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.2798023008245518, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.24634380479091839, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -4.516149797460022, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.927807957172148, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.0880049464548884, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.19931073713898853, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3258233471107772, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9143293806088942, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6929810730018333, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 401
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7089018401009164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3571249398762812, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6275337470761704, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44499432317088905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03497570011353483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.010925050962390381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5495990838566327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8632597969468812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13123021689491177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.600798332506701, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18017792383392806, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0631980387113358, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2293397402377098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.004906961613464711, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1945899461707413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.004612201133289501, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.045358532828007725, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.034328396270502215, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.047357268784256334, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14526061268312307, enabled: true}
history:
  - [0, 1.4050153861458288, 0.014050153861458288, 0.1397972658156606, 0, 48, 4, 6, 20, 0]
  - [1, 8.375803246125079, 0.34186034205592675, 1.3598366572281537, 0, 129, 5, 6, 20, 0]
  - [2, 8.375803246125079, 0.5669346468674206, 1.4295768248266447, 0, 200, 6, 6, 20, 0]
  - [3, 8.485782116510785, 1.2690641633631428, 1.9911782398541682, 0, 319, 5, 6, 20, 0]
  - [4, 10, 1.6204045037618593, 2.43950885347677, 0, 401, 7, 6, 20, 0]
  - [5, 10, 2.260979399012444, 3.1265867646325365, 0, 511, 9, 6, 20, 0]
  - [6, 10, 2.240127981412963, 3.228032613994508, 0, 600, 6, 6, 20, 0]
  - [7, 10, 2.3641636496514984, 3.2122461118618713, 0, 720, 7, 6, 20, 0]
  - [8, 10, 3.155988017703137, 3.483647910499537, 0, 800, 7, 6, 20, 0]
  - [9, 10, 3.3477154003771665, 3.6831860695551626, 0, 905, 8, 6, 20.01, 0.01]
  - [10, 10, 3.8433443496844673, 3.737689117123905, 0, 1000, 7, 6, 20.01, 0.01]
  - [11, 10, 3.063412442532762, 3.5017730547108465, 0, 1100, 9, 6, 20, 0]
  - [12, 10, 3.0632314227867865, 3.353938685297938, 0, 1200, 6, 6, 20, 0]
  - [13, 10, 3.029840279524866, 3.534907040943027, 0, 1300, 7, 6, 20, 0]
  - [14, 10, 4.091471359484554, 3.9804555159482318, 0, 1400, 7, 6, 20, 0]
  - [15, 10, 3.5443846514539583, 3.894980561584087, 0, 1500, 6, 6, 20, 0]
  - [16, 10, 2.9687727235970236, 3.5413233539435667, 0, 1600, 9, 6, 20, 0]
  - [17, 10, 3.929816975237826, 3.927402698238656, 0, 1700, 9, 6, 20, 0]
  - [18, 10, 3.85081100198557, 3.890432638749811, 0, 1800, 10, 6, 20, 0]
  - [19, 10, 4.223906961585587, 3.8915074090116386, 0, 1900, 9, 6, 20, 0]
  - [20, 10, 2.980493730894182, 3.452480620226651, 0, 2000, 7, 6, 20, 0]
  - [21, 10, 2.593233311524907, 3.076735104132298, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 3.0812731731284773, 3.1711901405667855, 0, 2200, 7, 6, 20, 0]
  - [23, 10, 4.022896805919735, 3.688517812838783, 0, 2300, 6, 6, 20, 0]
  - [24, 10, 3.3456771075006824, 3.3713422971036326, 0, 2400, 6, 6, 20, 0]
  - [25, 10, 2.840810877533769, 3.2829000866567912, 0, 2500, 6, 6, 20, 0]
  - [26, 10, 3.2650962272822968, 3.6594915137532733, 0, 2600, 6, 6, 20, 0]
  - [27, 10, 3.272164112659135, 3.3273905597992464, 0, 2700, 4, 6, 20, 0]
  - [28, 10, 3.325948699026813, 3.6097386459020644, 0, 2800, 5, 6, 20, 0]
  - [29, 10, 3.178779939035337, 3.5960025246567877, 0, 2900, 3, 6, 20, 0]
  - [30, 10, 2.9353031770147027, 3.2383475686185013, 0, 3000, 5, 6, 20, 0]
  - [31, 10, 3.0163812195903366, 3.2425061820400947, 0, 3100, 4, 6, 20, 0]
  - [32, 10, 2.5210338772714094, 2.994140985795499, 0, 3200, 7, 6, 20, 0]
  - [33, 10, 2.9168410580153825, 3.0097832111983513, 0, 3300, 8, 6, 20, 0]
  - [34, 10, 2.858483703632841, 3.3516384106531176, 0, 3400, 6, 6, 20, 0]
  - [35, 10, 3.9495930345216768, 3.602778037183274, 0, 3500, 10, 6, 20, 0]
  - [36, 10, 3.6680381592377223, 3.905453315118972, 0, 3600, 9, 6, 20, 0]
  - [37, 10, 3.5781167003883234, 3.736219121536858, 0, 3700, 9, 6, 20, 0]
  - [38, 10, 3.155350927122013, 3.556983460322569, 0, 3800, 11, 6, 20, 0]
  - [39, 10, 4.153761994529415, 3.98903441764699, 0, 3900, 10, 6, 20, 0]
  - [40, 10, 4.8477266830784975, 4.416672303356427, 0, 4000, 7, 6, 20, 0]
  - [41, 10, 3.1841144723459536, 3.9036163300926603, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 3.291887734703185, 3.6917916096112307, 0, 4200, 8, 6, 20, 0]
  - [43, 10, 3.223809348526578, 3.698050335085338, 0, 4300, 8, 6, 20, 0]
  - [44, 10, 3.788751033029443, 3.9672562054926774, 0, 4400, 8, 6, 20, 0]
  - [45, 10, 3.4045042863054467, 3.69064874135596, 0, 4500, 10, 6, 20, 0]
  - [46, 10, 4.3722308072094105, 4.0121873593576405, 0, 4600, 6, 6, 20, 0]
  - [47, 10, 4.61790297745836, 4.132577998263551, 0, 4700, 10, 6, 20, 0]
  - [48, 10, 3.429314345582137, 3.6664031121629916, 0, 4800, 11, 6, 20, 0]
  - [49, 10, 3.6065688251561654, 3.700384985811298, 0, 4900, 12, 6, 20, 0]
  - [50, 10, 3.5541862260804247, 3.91857194339135, 0, 5000, 12, 6, 20, 0]
  - [51, 10, 3.864732589404462, 3.6952095105103338, 0, 5100, 8, 6, 20, 0]
  - [52, 10, 3.9131298733539808, 3.9092658245555847, 0, 5200, 7, 6, 20, 0]
  - [53, 10, 3.4074429812465725, 3.8181417558789263, 0, 5300, 7, 6, 20, 0]
  - [54, 10, 3.8596907582830284, 4.038610467076035, 0, 5400, 9, 6, 20.01, 0.01]
  - [55, 10, 3.3330061330551666, 3.7264890897442906, 0, 5500, 7, 6, 20, 0]
  - [56, 10, 3.1205819477475694, 3.6499889081771304, 0, 5600, 11, 6, 20, 0]
  - [57, 10, 3.120691168319164, 3.7555991727919915, 0, 5700, 13, 6, 20, 0]
  - [58, 10, 3.7061799808207216, 3.9869726158226033, 0, 5800, 10, 6, 20, 0]
  - [59, 10, 4.631980090453056, 3.992083965064988, 0, 5900, 11, 6, 20, 0]
  - [60, 10, 4.4828430817644325, 4.004951505587945, 0, 6000, 11, 6, 20, 0]
  - [61, 10, 4.102867261302723, 4.07928213237591, 0, 6100, 9, 6, 20, 0]
  - [62, 10, 4.342374143517594, 3.80067982896792, 0, 6200, 10, 6, 20.01, 0.01]
  - [63, 10, 4.208585078833298, 3.8495385930038486, 0, 6300, 8, 6, 20.01, 0.02]
  - [64, 10, 4.1032110465564156, 3.9574055601978726, 0, 6400, 11, 6, 20.07, 0.05]
  - [65, 10, 4.204574482152757, 4.046600322946194, 0, 6500, 10, 6, 19.92, 0]
  - [66, 10, 4.3279900808468215, 4.0659365374783345, 0, 6600, 7, 6, 19.98, 0]
  - [67, 10, 4.80408291226762, 4.146841980313403, 0, 6700, 12, 6, 20, 0]
  - [68, 10, 4.292182263586185, 4.24284687704279, 0, 6800, 7, 6, 20, 0]
  - [69, 10, 4.004263416413512, 4.00421255214302, 0, 6900, 8, 6, 20, 0]
  - [70, 10, 3.502090375875867, 3.958051331029558, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 4.320759224234671, 4.082151475921375, 0, 7100, 10, 6, 20, 0]
  - [72, 10, 4.473774639432107, 4.165040104828365, 0, 7200, 10, 6, 20, 0]
  - [73, 10, 4.5382913742674935, 4.245178391833742, 0, 7300, 10, 6, 20, 0]
  - [74, 10, 4.596281142163226, 4.192233741177337, 0, 7400, 10, 6, 20, 0]
  - [75, 10, 4.209590987028035, 4.034957002352873, 0, 7500, 9, 6, 20, 0]
  - [76, 10, 4.111829425315104, 3.9880989756717695, 0, 7600, 8, 6, 20, 0]
  - [77, 10, 4.212505181877616, 4.111554415369889, 0, 7700, 7, 6, 20, 0]
  - [78, 10, 3.6435428856371046, 4.051948837924042, 0, 7800, 9, 6, 20, 0]
  - [79, 10, 3.5275709507984083, 3.685841094324397, 0, 7900, 8, 6, 20.01, 0.01]
  - [80, 10, 3.645622543065148, 3.795251033396014, 0, 8000, 7, 6, 20, 0]
  - [81, 10, 3.5003073066937342, 3.96755727663134, 0, 8100, 8, 6, 20, 0]
  - [82, 10, 4.100115483438505, 4.031996918554005, 0, 8200, 9, 6, 20, 0]
  - [83, 10, 5.193038143071758, 4.040240439974055, 0, 8300, 7, 6, 20, 0]
  - [84, 10, 3.862355153869856, 4.296012937090523, 0, 8400, 8, 6, 20, 0]
  - [85, 10, 4.7201706655613584, 4.200382100075369, 0, 8500, 10, 6, 20, 0]
  - [86, 10, 3.872817904014296, 4.119757653540459, 0, 8600, 10, 6, 20, 0]
  - [87, 10, 4.338220047938021, 4.2322216516976, 0, 8700, 11, 6, 20, 0]
  - [88, 10, 4.229290760714617, 4.346413442355222, 0, 8800, 10, 6, 20, 0]
  - [89, 10, 4.184074846618226, 4.381463047707817, 0, 8900, 9, 6, 20, 0]
  - [90, 10, 4.781470068041, 4.357318170026443, 0, 9000, 8, 6, 20, 0]
  - [91, 10, 3.8034774513128746, 4.278042675161537, 0, 9100, 10, 6, 20, 0]
  - [92, 10, 3.6779815288664452, 4.021450944811373, 0, 9200, 12, 6, 20, 0]
  - [93, 10, 4.864285399723517, 4.112131893262969, 0, 9300, 9, 6, 20, 0]
  - [94, 10, 4.235318303542798, 4.195264063385038, 0, 9400, 12, 6, 20, 0]
  - [95, 10, 3.8854382172925663, 4.326672619279377, 0, 9500, 12, 6, 20, 0]
  - [96, 10, 3.6748735113991553, 4.202450274812408, 0, 9600, 12, 6, 20, 0]
  - [97, 10, 3.239340206477061, 3.8976576671833922, 0, 9700, 9, 6, 20, 0]
  - [98, 10, 2.9770994933226693, 3.7920540832908185, 0, 9800, 7, 6, 20, 0]
  - [99, 10, 3.888547504465172, 3.9458742159338964, 0, 9900, 14, 6, 20, 0]
# checksum fnv1a64 bfde124321adfdb1
