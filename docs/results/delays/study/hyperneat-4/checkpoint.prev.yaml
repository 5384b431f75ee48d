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

rng: 4853499326236237948 17957184670648837093 9699041505092782235 5524124420223358181 5527853706082932113 9154556956209021478 15219334801733802473 13249477418082264387 5734509706029163803 9585760451965597735 2272925277578689736 12194820837151114457 1148513571582533617 17176972657706677306 53971807156817321 15383297452161786385 18138959902051905661 13513639185461966720 9224501610304290921 3067876217826028039 347842246752940842 10315610654784230499 9477005739542081176 16025339349941391648 9010789829014034106 13701478773716796191 69674573887500470 14305050878767110874 11630172805743591394 10022480115048556796 15588864370886142467 4102067479257288772 9042748199706445784 7703337568181618462 8551168739470039729 9110392645359962109 900717730410617092 7211588701794002218 15154659849840382917 17577267336347130062 7484073544574533999 8801442500309309763 7765096130915113952 17837602789747246963 8565347317709520634 3046704810320690369 16648218653087134951 13564457679311850248 13240134824768620020 6732164004367760501 4137594258900711318 3542734573607815636 16242028934210855970 16294946596207663371 7121412739436829701 13291598135549661320 3746495960541573935 8936107014762314416 12282830479191814311 7028574545376069558 10062557641754852865 455557321224837631 13157005075200518563 8289781589505131352 14727558016485453799 6125235824505000781 4730659555104144569 10200378461584387224 1693041615255740368 8883861692152911251 5825135417795688251 17864119030761697113 1459776451699121653 16875104276175731 15996294904357213358 12488846450182180277 16761178987946188074 3128987788855955268 5190445816128408209 13558015252084770577 1025496160622819149 18025973879987903970 3459916550559301203 6031901737551158535 1162847776415545761 13306447772370312925 5985360200746348606 13984443661199972074 9826731943835041866 5288525144250523758 1356138960452227762 16708420557350290795 12855149016835248861 13682168438916087850 17776324733604696586 2641559620203654087 7611663795370916611 16183491255284616056 4433619065728310531 7224394535168624816 10589929914532420632 5571160512746629564 1713463346213344676 12141264801254657651 2175642184398578454 10559554295253016716 15757741369013558236 11876995750634198354 757318824614543496 2207548995053452811 6194005917028025441 12528165967937816437 17571372173629940709 17585049956736137399 2165247671165408816 18292583601379694357 15313741868414895539 7155390253529715504 2552247061210331273 15250517003951040250 11355642898356578371 3245605727550984750 18181992528730680695 13370541597570525342 14461858554236709456 10456386033982515607 10269389631256639029 10877586657814690266 4442746416751224797 10775420072436428734 9379664426733431159 12666036569545430921 18140776093607734405 6216039015454206523 10537401593495514110 15914573676250020449 3164760024530465040 4925849012448459466 13316628420850031418 3119904762794875602 5381177868406273450 924908834598931993 5865233648357509574 2707489658035061973 7408632914682691424 2631388680509473988 8617126076984992314 6629566983711431620 12836264796379348037 9154425870093549438 10891774205017903652 11332499526304394303 2237525521240979114 5736012341102061153 565418247177051416 758702836451957116 1285330501328550434 11659215749946017305 497382435848349565 18003871513929628281 8529196848534700225 12947792497619673882 15321347702437601809 11092137494324854997 13991210218734125591 3960534270622811422 14593767995927884552 2889508376869864296 18116240372271917884 6368154603599240745 10998203007591358598 3240280010989823117 8474533059358752030 10311399986869856720 3363380040465950673 5895012484015342212 15448186642041087505 18440128362367207246 5069258450886537970 892049079976136274 14249994584387995809 11827653901984201639 7892495715570899501 17002407704964078225 16073689858165260526 13526411427836843038 6472425133843226339 2699801003770083848 14041984766484849477 10384839332802929061 13613704062819586984 9588568189167424327 8913044872506557083 14585389568370924156 10137209375058544236 18206045372958565807 7751595354645067213 2352756976018558441 10351020091050278090 8463739045109949899 7086082521179636715 10672638437961415161 9177022203900397156 6275996934019288766 13539306414484831087 1277334999266057880 13078718994569120598 8674680151000343273 12964390852958606265 8244155016970236410 15492669535228745763 5807155487680239236 3718729325576381638 13682689186516512122 1281723846366069555 6895330393500324726 12876871590832474604 17785386690259702730 10238011424079351791 12853969235623999362 4904379807555091026 14876024173590480695 9675934244541913166 6020835073741803125 1036471362430755751 7694833688255308068 4365849117616297424 13852897574073080966 7608650466401511365 5701188847968521111 9015689534608787043 4295697808837831383 3842269865235601057 4480689775159697463 8464777539494787844 11230875405862405650 12634139946818630299 13121732076899702807 1740682502886758623 6023778865317766692 8982391207912466229 1600473030787091943 10745718724110415717 12812235138715782239 1799985191898576145 4539270574604564560 14967546754360923315 779588132917569459 17676125949590131565 6353040780893984074 11089121625989120921 9253306844366908890 17554822224471469008 13215905226756439094 2683104174415609307 15762051079155349877 14023731397885035614 14898099442038931272 6834297834052897996 8382350233280730353 8641340480983361894 7768738041594873740 9918677115337568476 7876328209518896209 11825755252256038656 8767626108501267765 15322520001161000384 12841903942090368367 2201423938977539838 9361794022786589594 16855276320162752221 15987376784930597385 17252221155027132039 16695718228375964227 895157740358327079 2642759238067283279 18208146706995819605 8409141173195210806 11588344752401417051 1006841447391763997 8279879785775611374 2013684877101121208 6131172787070312168 15331951095898698071 10347322947188733655 12192060695521899867 10998351788298114770 8087872361626462608 10182669608275549487 2742324817109565846 11906738936342718824 7833352007016826360 2196293285330054047 13884352364860064576 11509536051171223961 15270523129909982233 7611994080698487193 7806347809613467099 15734568616762059422 6314333196371773034 13365020579678128478 8706881545680698416 8584794629959135121 1807830673567124234 4095875084743314045 8987348242358135156 1740725585579979000 6845358149270691262 16062831537082051512 1882877839351215614 1729368468026763855 4445657523012798786 258
next_genome_id: 10000
next_species_id: 20
threshold: 6
innovations:
  next_node: 14
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 10, 16], [1, 5, 1], [1, 6, 6], [1, 7, 10], [1, 12, 20], [2, 5, 2], [2, 6, 7], [2, 8, 12], [3, 5, 3], [3, 6, 8], [3, 9, 14], [4, 5, 4], [4, 6, 9], [4, 11, 18], [4, 13, 22], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 6, 17], [11, 6, 19], [12, 5, 21], [13, 5, 23]]
  splits: [[0, 6, 10], [1, 5, 12], [1, 6, 7], [2, 6, 8], [3, 5, 9], [4, 5, 13], [4, 6, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4125553393714394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4007076855561302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5980817179836024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5848750607687985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10891202894349661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2301604903731556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.557360760589379, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.358715143523069, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9722445836907638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.53702896410002, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7671643929551559, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4007076855561302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0427310046160296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6899934408621213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0431670626921803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22153022804283473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.9354233404805425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9074136337354495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9669338853780576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.133215402000004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5921362838405924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9009361922755237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3893142930246416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7817337327610037, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8692328409886176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6916827030591732, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.347952303992255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1004201244638858, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.450537849667487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5921362838405924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4768492531553643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.933807456435064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7378341076074386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35072547630463635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.437429883542688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6916827030591732, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9605523532357718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7900349645985567, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.681443134395877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.898404134969125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4996763935845367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40985943245069123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7543930148721274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.848567358623457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.550659742245331, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.773368946783873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5992952475517406, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07344030719302724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5921362838405924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9009361922755237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5658609486740906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0591416508924965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.11466821046665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7253341996812871, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8816166847208582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3294052610153535, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.653901625158942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.864268287805082, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5172958802544982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28936565741478837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0591416508924965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4486055021619513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9344509033300956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9739707052046387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1126835051965585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4007076855561302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.795198458710804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4996763935845367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7378341076074386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35072547630463635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9019562523298319, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.390243312991907, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8838840958593687, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4007076855561302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0427310046160296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3893142930246416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33051785653332866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35072547630463635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4486055021619513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0402136171783434, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.347952303992255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1656452905745711, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1211501508270119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.842661831278777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.032288471242805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5397152346649965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5453112603955018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9803202554734718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8692328409886176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4454971228375125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.832976621062753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9934510937129917, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3409095475266084, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4007076855561302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0427310046160296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6899934408621213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.525613646364104, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35072547630463635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.941537071604943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9074136337354495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.773368946783873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1656452905745711, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3709250830236508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6184599386647185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6052761978675588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.154812954978585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35072547630463635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 6.068043744520672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0729623980438392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.832976621062753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09922962831033999, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9873066124004556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.471361603377037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5686163472482448, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.627806545270246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33318376405880135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3086623520598542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7500784758558305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9155602176384847, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.061042515649265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.129986241325039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0036648896005467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5453112603955018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33318376405880135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.646652288162998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4454971228375125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.347952303992255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15355292544279764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3539994529886497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.965416518442772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6012684128491632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.154812954978585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3012801452048187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.2276579571585478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3086623520598542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.406776132066322, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07344030719302724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.782966652504519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4768492531553643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4996763935845367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1759274574968448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5480389474436933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.880737008697538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.024581758117407815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.556240785650806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7900349645985567, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1486089074670611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.782966652504519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1942534910351201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0591416508924965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4486055021619513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7324391071662584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8845408430613215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6899934408621213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6841499119593775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19572475039964843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.941537071604943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.832976621062753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.406776132066322, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5921362838405924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9009361922755237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0135950309965645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0591416508924965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4486055021619513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2811505651449254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.347952303992255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1004201244638858, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.133215402000004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4715088086911665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6430650646418963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9919267132358305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7378341076074386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7543930148721274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8692328409886176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5380878599184282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2944996770507555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5173828578218709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0633192726610834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3111826415047907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8783708407650879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.071250290153102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9803202554734718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8608830429538425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7745743615129665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8612505540321005, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10972492585197602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.782966652504519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1884975172080274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6899934408621213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1318218450320703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5480389474436933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.8279358909405286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3716960198887849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.832976621062753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3294052610153535, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48815968545731503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.895018515280158, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.534078412865642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7332911348951092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2211752935456997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3774636261343212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4028370702970301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9670253972032155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.390243312991907, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5173828578218709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6763033459729466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1942534910351201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.071250290153102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19572475039964843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.941537071604943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3759368829427716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5656772038662696, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2989424813938757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9009361922755237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5658609486740906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5522141547883537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.169817329278055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0341091259179076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.347952303992255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.792491181469603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3907224642385447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5848750607687985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10891202894349661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2120544997848324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.557360760589379, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032119797038309555, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.508690774765385, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.343038567398387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5921362838405924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9009361922755237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0218364075985555, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0591416508924965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.108386943475542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4332660059976801, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3242468082982186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7642905128582631, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.061042515649265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.831367067534813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2716060574874986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4345863799296594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33318376405880135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5382070861329932, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4672972363671324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2580676670925629, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1211501508270119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.156692932963857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1308448892260627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0218364075985555, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5453112603955018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33318376405880135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.108386943475542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4454971228375125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.832976621062753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6701117652851908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.471361603377037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0427310046160296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6899934408621213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2089196950624839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35072547630463635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.561271351223974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2118280129164392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.832976621062753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1656452905745711, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4007076855561302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6430650646418963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9919267132358305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0431670626921803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5480389474436933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.848567358623457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04627451804876115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.773368946783873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1762472856901822, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5921362838405924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10197483877739844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08210914240202905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7225323132347802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09290365986979543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.2384736068275104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.025752020591786107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2944996770507555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2256499002863244, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9606279780240371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.471361603377037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.996715220208506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.058598760215036, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9803202554734718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.402185580433193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6916827030591732, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21855997050348241, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0757427989257677, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0278131006863087, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.21397649572079, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2738829194115768, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0591416508924965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4486055021619513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38264861151383145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9739707052046387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1004201244638858, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9606279780240371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.471361603377037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.050870965157293, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6012684128491632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5835231110144043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19572475039964843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.069715922176237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.023482207574701652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1517524966141381, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4125553393714394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4582011378380733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4365646378530537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08133766204155024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.154812954978585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35072547630463635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.8279358909405286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9074136337354495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9722445836907638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8655909349019855, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7028085717928317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.091555246845223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.867508815902426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9111828259473909, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3106800414175521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21083705408999476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7976036682486114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4672972363671324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.861221210385274, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5964337864574846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5525843117514797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6495079217783406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1654930608439922, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6950057846851276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19572475039964843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.561271351223974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3759368829427716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5659991135183056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.199620593013317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9919267132358305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5365795966930678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7543930148721274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.2834762676568174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0341091259179076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8384445335589663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9994214664558522, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3682960495231118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7214919018752504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.446234412443537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.977153338576043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.071250290153102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19572475039964843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.941537071604943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.396832671275492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3759368829427716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5173828578218709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4007076855561302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6106850245546065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.947375623010506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2789679749056626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.262857258379801, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.941537071604943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18249278374636613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.202611804021098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1211501508270119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7493115513597821, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.032288471242805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.255583744994413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5453112603955018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6782354454272845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.108386943475542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47676967414085597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.832976621062753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.653901625158942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.864268287805082, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5233168032086404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28936565741478837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09290365986979543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.2384736068275104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.025752020591786107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9739707052046387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07344030719302724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.782966652504519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9919267132358305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0056141969558703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.313832215593423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3716960198887849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5511893331317859, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3294052610153535, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9606279780240371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.471361603377037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1991016039353073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8441933368788569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10891202894349661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3657095644478212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4928623718660647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.358715143523069, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5433011582805906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5173828578218709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6763033459729466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1942534910351201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.071250290153102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06587309087832038, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.941537071604943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.518689104007738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1517524966141381, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8121906799647043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4582011378380733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1884975172080274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6899934408621213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.154812954978585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03235125841248737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.8279358909405286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06882024025992489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9739707052046387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1211501508270119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7214919018752504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.795198458710804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5172958802544982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5453112603955018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33318376405880135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.108386943475542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4454971228375125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81743362657137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4715088086911665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6430650646418963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9919267132358305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24740245945835904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.253413711584952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5380878599184282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.773368946783873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5992952475517406, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5472744557209177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.079415965667053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.498793786974974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1942534910351201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7378341076074386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19572475039964843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.839735713357238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3254222980318561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3759368829427716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1211501508270119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.156692932963857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.032288471242805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0218364075985555, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5453112603955018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33318376405880135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.108386943475542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4454971228375125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.832976621062753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1858295665707583, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1211501508270119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19573831615019133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.048590121066117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9864833012833726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5453112603955018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35072547630463635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.108386943475542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9074136337354495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.832976621062753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1656452905745711, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4715088086911665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0427310046160296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.626009296576564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35072547630463635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.4949322080084535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9074136337354495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.5866310881578967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1656452905745711, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.133215402000004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4007076855561302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4768492531553643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4996763935845367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7378341076074386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35072547630463635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.437429883542688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3028891487910887, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7900349645985567, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1211501508270119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.156692932963857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.032288471242805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0218364075985555, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5453112603955018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33318376405880135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.108386943475542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5995548240965904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8959874932764949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7575437594855801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.061042515649265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9009361922755237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.947375623010506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6656302690957743, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.46818555532866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3952816807421575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18249278374636613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.464189435460137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1004201244638858, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5173828578218709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.156692932963857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3111826415047907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0218364075985555, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.071250290153102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49667265569860874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4454971228375125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.1219831828584805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1517524966141381, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8121906799647043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2124599059360195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.795198458710804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5172958802544982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1910501397025863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3774636261343212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06882024025992489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9739707052046387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8058576538103126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1850680138958944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4768492531553643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4996763935845367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10891202894349661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2301604903731556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8085461755181378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9793293379847621, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.832976621062753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.53702896410002, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5324944290687346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9919267132358305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09866341296537362, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7543930148721274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.561271351223974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1352600033410638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5992952475517406, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5554248136342432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0633192726610834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8401253373642075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5172958802544982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.071250290153102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3774636261343212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9739707052046387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1517524966141381, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07344030719302724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8614489141070516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5172958802544982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4345863799296594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0269104939317075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8839676527176166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06882024025992489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.232842817608938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3653515002808359, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4715088086911665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7831699835216033, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9815188815446274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4700902430885046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.211588846759859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.8279358909405286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5908491784135386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.773368946783873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5992952475517406, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5173828578218709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6763033459729466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.241953577751513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1942534910351201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0431670626921803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5480389474436933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3952816807421575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9669338853780576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5189365400151688, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14403052370218994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.182964468316684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1884975172080274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5848750607687985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.154812954978585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.705668737932208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.8279358909405286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.358715143523069, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.832976621062753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.53702896410002, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5173828578218709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4715088086911665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.38892806752498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5842101995134232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.071250290153102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7353577034562594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.941537071604943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.773368946783873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1517524966141381, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5228181440924062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5921362838405924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3111826415047907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6818566729707832, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0504626341997787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49667265569860874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8288831110836667, enabled: true}
  - id: 9967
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
      - {innovation: 0, source: 0, target: 5, weight: 2.1126835051965585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7214919018752504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.534078412865642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5172958802544982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.022580373108662122, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3774636261343212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6916827030591732, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.390243312991907, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8121906799647043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.9530110362586695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.864268287805082, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3573657676690067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28936565741478837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09290365986979543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.2384736068275104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.025752020591786107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9739707052046387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.696511584434327, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3528727194353459, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5921362838405924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9009361922755237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5658609486740906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3106800414175521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7475563319617502, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.848567358623457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7324391071662584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7782025438360232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.508690774765385, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.061042515649265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9009361922755237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3893142930246416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0591416508924965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4486055021619513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0341091259179076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.347952303992255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7029847450668445, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1126835051965585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.912261764842524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.632184145440331, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0520520296398266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3894024505892002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3774636261343212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.121313258462075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4672972363671324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4002418261305893, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.310268292997928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.632184145440331, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0520520296398266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4345863799296594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33318376405880135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8923928395710288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2532602162922638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.773368946783873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9499636979222794, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.912261764842524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.632184145440331, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0520520296398266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4345863799296594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4806032358414658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0341091259179076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4672972363671324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9499636979222794, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5173828578218709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2291763238108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.534078412865642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.933807456435064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.071250290153102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2880165991554442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1517524966141381, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4125553393714394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.690083358887398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1884975172080274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6899934408621213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.154812954978585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35072547630463635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.557360760589379, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.358715143523069, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9722445836907638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.406776132066322, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8694143647703574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4582011378380733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1884975172080274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7071790912658786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2472206317073683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1502616192316832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.6259615115112807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06882024025992489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9739707052046387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8411581870131906, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.653901625158942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9009361922755237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1945077007412181, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0591416508924965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8113209499125715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0341091259179076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.347952303992255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11692741288641884, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.653901625158942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.864268287805082, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3893142930246416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6651833019185531, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7997439555792045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4486055021619513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.025752020591786107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.347952303992255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8227507819279024, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4163443279100045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8614489141070516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3111826415047907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6818566729707832, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8457447819641943, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4416943996215086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06882024025992489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3402941018174572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7214919018752504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.795198458710804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.973421330944803, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.324089077622441, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7543930148721274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5380878599184282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.773368946783873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4842857862750884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.482412868432532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1942534910351201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19572475039964843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1746996147481945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0341091259179076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.185025301170837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1004201244638858, enabled: true}
  - id: 9982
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
      - {innovation: 0, source: 0, target: 5, weight: 2.1126835051965585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8191045474704954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.795198458710804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4883615316275216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6595379332796452, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3774636261343212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06882024025992489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5207729657689493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10717858926486401, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7500474495024478, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.782966652504519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2473855289738325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4345863799296594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5480389474436933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8839676527176166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9273236044523208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.556240785650806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3294052610153535, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4125553393714394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.694614520560513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5980817179836024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5848750607687985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10891202894349661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2301604903731556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.557360760589379, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.358715143523069, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9722445836907638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.53702896410002, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.802773471220648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0427310046160296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6899934408621213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.995621851292697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08930645402603488, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.4949322080084535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9074136337354495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.832976621062753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1656452905745711, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5173828578218709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0633192726610834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6818566729707832, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4345863799296594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22609998828914396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8839676527176166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3716960198887849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3679494388378839, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1517524966141381, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5173828578218709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4715088086911665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8401253373642075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1928729223184347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28936565741478837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9695098964135427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1726206042726863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.773368946783873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4007076855561302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1884975172080274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5848750607687985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.154812954978585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19295662405671787, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.8279358909405286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.358715143523069, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.151420479422888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7061615791802145, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5450869274639851, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.22283353297522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1190010013072558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0591416508924965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4486055021619513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4775645764521168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1004201244638858, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1126835051965585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7214919018752504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.795198458710804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5172958802544982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2211752935456997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49667265569860874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1633758184246945, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1517524966141381, enabled: true}
  - id: 9991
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
      - {innovation: 0, source: 0, target: 5, weight: 1.8121906799647043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7214919018752504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8401253373642075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5172958802544982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28936565741478837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6103978562213819, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11675514837591006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9739707052046387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.160665560249206, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4588070011250206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4007076855561302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6899934408621213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0431670626921803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35072547630463635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.4949322080084535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18249278374636613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.832976621062753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48136240754125653, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5173828578218709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.628139114681975, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.534078412865642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4430504481481614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2518116499471037, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9803202554734718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8692328409886176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4190365576674906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.773368946783873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.585837513034814, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9606279780240371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.471361603377037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3111826415047907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6012684128491632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0431670626921803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49667265569860874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9136430817968237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.792491181469603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5836547201691651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0461408261833787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3106800414175521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6155245919472485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.7229534547282594, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.025752020591786107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.309354094423727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9364400165866273, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27396080224792985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.7228395744441576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3907224642385447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0461408261833787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1927663874598897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7543930148721274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.848567358623457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.025752020591786107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.914025684019476, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8121906799647043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3135957077383176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5843557531287487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0520520296398266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.806464672303407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3774636261343212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23073940401736606, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.779436341388152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5921362838405924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.7110495241578825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5658609486740906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0591416508924965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8176505525648734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45411331750210465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.653901625158942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9009361922755237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3893142930246416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28936565741478837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09290365986979543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4486055021619513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0341091259179076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9208196200974785, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2534048882506847, enabled: true}
species:
  - id: 0
    best_fitness: 2.7775901386654436
    last_improved: 67
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9822
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.2342914156484874, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.471361603377037, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.5172958802544982, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.41704545234880475, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3012801452048187, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.3952816807421575, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7088023165291292, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1824434760457647, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.47105926446033375, enabled: true}
champion:
  fitness: 2.7775901386654436
  generation: 67
  genome:
    id: 6729
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4125553393714394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4007076855561302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5980817179836024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5848750607687985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10891202894349661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2301604903731556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.557360760589379, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.358715143523069, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9722445836907638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.53702896410002, enabled: true}
history:
  - [0, 1.2678464158777715e-200, 2.116739798616919e-202, 0, 0, 74, 1, 6, 10, 0]
  - [1, 5.528799898047978e-138, 5.528799898047978e-140, 5.501086440834103e-139, 0, 101, 1, 6, 10, 0]
  - [2, 2.803461959579256e-56, 2.8034619595792558e-58, 2.7894094301876636e-57, 0, 239, 1, 6, 10, 0]
  - [3, 2.803461959579256e-56, 2.8034619595792558e-58, 2.789409430187662e-57, 0, 300, 1, 6, 10, 0]
  - [4, 2.803461959579256e-56, 2.8034619595792558e-58, 2.789409430187662e-57, 0, 400, 1, 6, 10, 0]
  - [5, 2.803461959579256e-56, 2.8034619595792558e-58, 2.789409430187662e-57, 0, 500, 1, 6, 10, 0]
  - [6, 2.803461959579256e-56, 2.8034619595792558e-58, 2.789409430187662e-57, 0, 600, 1, 6, 10, 0]
  - [7, 2.803461959579256e-56, 2.8034619595792558e-58, 2.789409430187662e-57, 0, 700, 1, 6, 10, 0]
  - [8, 2.803461959579256e-56, 2.8034619595792558e-58, 2.789409430187662e-57, 0, 800, 1, 6, 10, 0]
  - [9, 2.803461959579256e-56, 2.8034619595792558e-58, 2.789409430187662e-57, 0, 900, 2, 6, 10, 0]
  - [10, 7.621863845882562e-08, 7.621863845882562e-10, 7.583658773990304e-09, 0, 1042, 1, 6, 10, 0]
  - [11, 7.621863845882562e-08, 7.621863845882562e-10, 7.58365877399031e-09, 0, 1100, 2, 6, 10, 0]
  - [12, 7.621863845882562e-08, 7.621863845882562e-10, 7.58365877399031e-09, 0, 1200, 2, 6, 10, 0]
  - [13, 7.621863845882562e-08, 7.621863845883617e-10, 7.58365877399029e-09, 0, 1300, 1, 6, 10, 0]
  - [14, 7.621863845882562e-08, 7.621863845882562e-10, 7.58365877399031e-09, 0, 1400, 2, 6, 10, 0]
  - [15, 7.621863845882562e-08, 7.621863845882562e-10, 7.58365877399031e-09, 0, 1500, 1, 6, 10.01, 0.01]
  - [16, 7.621863845882562e-08, 7.621863845882562e-10, 7.58365877399031e-09, 0, 1600, 2, 6, 10.06, 0.08]
  - [17, 0.025783247192200254, 0.00025783323410838715, 0.0025654006278139777, 0, 1730, 1, 6, 10, 0]
  - [18, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 1800, 1, 6, 10, 0]
  - [19, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 1900, 2, 6, 10, 0]
  - [20, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 2000, 2, 6, 10, 0]
  - [21, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 2100, 1, 6, 10.01, 0.01]
  - [22, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 2200, 1, 6, 10, 0]
  - [23, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 2300, 2, 6, 10.01, 0.01]
  - [24, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 2400, 1, 6, 10, 0]
  - [25, 0.025783247192200254, 0.00025783275575331306, 0.0025654006758808095, 0, 2500, 2, 6, 10, 0]
  - [26, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 2600, 2, 6, 10, 0]
  - [27, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 2700, 1, 6, 10, 0]
  - [28, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 2800, 2, 6, 10, 0]
  - [29, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 2900, 2, 6, 10, 0]
  - [30, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 3000, 2, 6, 10, 0]
  - [31, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 3100, 3, 6, 10, 0]
  - [32, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 3200, 1, 6, 10, 0]
  - [33, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 3300, 1, 6, 10, 0]
  - [34, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 3400, 1, 6, 10, 0]
  - [35, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 3500, 1, 6, 10.01, 0.01]
  - [36, 1.5216870673997651, 0.015474703145919652, 0.15140177222153128, 0, 3667, 1, 6, 9.98, 0.01]
  - [37, 1.5216870673997651, 0.030508689701823997, 0.21302678751764034, 0, 3700, 1, 6, 10, 0]
  - [38, 1.5216870673997651, 0.01571379396446688, 0.1514367368435428, 0, 3800, 1, 6, 10, 0]
  - [39, 1.5216870673997651, 0.015216870673997651, 0.1514059515270374, 0, 3900, 1, 6, 10, 0]
  - [40, 1.5216870673997651, 0.015342488419425496, 0.15139848526921718, 0, 4000, 1, 6, 10, 0]
  - [41, 1.5216870673997651, 0.015216874871788064, 0.15140595110515004, 0, 4100, 1, 6, 10, 0]
  - [42, 1.5216870673997651, 0.023148266709288805, 0.17002993079490886, 0, 4200, 1, 6, 10, 0]
  - [43, 1.5216870673997651, 0.017047687331236135, 0.1523150700363447, 0, 4300, 2, 6, 10, 0]
  - [44, 1.5216870673997651, 0.015216870673997651, 0.1514059515270374, 0, 4400, 1, 6, 10, 0]
  - [45, 1.5216870673997651, 0.015216870673997651, 0.1514059515270374, 0, 4500, 1, 6, 10, 0]
  - [46, 1.5216870673997651, 0.016455376058357563, 0.15175963227115047, 0, 4600, 2, 6, 10.02, 0.02]
  - [47, 1.5216870673997651, 0.015218578065034117, 0.15140578088076337, 0, 4700, 1, 6, 10, 0]
  - [48, 1.5216870673997651, 0.027325002154983725, 0.1925340083315974, 0, 4800, 2, 6, 10, 0]
  - [49, 1.5216870673997651, 0.015610370406071572, 0.151417026290363, 0, 4900, 1, 6, 10, 0]
  - [50, 1.5216870673997651, 0.023475450710413827, 0.17153591721249975, 0, 5000, 1, 6, 10, 0]
  - [51, 1.5216870673997651, 0.015216870673997707, 0.1514059515270374, 0, 5100, 1, 6, 10, 0]
  - [52, 1.5216870673997651, 0.015216870724597384, 0.15140595152195246, 0, 5200, 1, 6, 10, 0]
  - [53, 1.5216870673997651, 0.015216870673997651, 0.1514059515270374, 0, 5300, 1, 6, 10, 0]
  - [54, 1.5216870673997651, 0.015216870673997651, 0.1514059515270374, 0, 5400, 1, 6, 10, 0]
  - [55, 1.5216870673997651, 0.015216870675019797, 0.15140595152693606, 0, 5500, 1, 6, 10, 0]
  - [56, 1.5216870673997651, 0.015217491110731816, 0.15140588929006207, 0, 5600, 1, 6, 10, 0]
  - [57, 1.5216870673997651, 0.015217223191773245, 0.151405916118485, 0, 5700, 1, 6, 10, 0]
  - [58, 1.5216870673997651, 0.015217648894649733, 0.1514058735109009, 0, 5800, 1, 6, 10, 0]
  - [59, 1.5216870673997651, 0.026599916858713504, 0.1881625195897524, 0, 5900, 1, 6, 10, 0]
  - [60, 1.5216870673997651, 0.015216870674268775, 0.15140595152701078, 0, 6000, 1, 6, 10.01, 0.01]
  - [61, 1.5216870673997651, 0.01536857987779092, 0.1513982077058235, 0, 6100, 1, 6, 10, 0]
  - [62, 1.5714453139360591, 0.03093132421330244, 0.21654785207949934, 0, 6240, 2, 6, 10, 0]
  - [63, 1.5714453139360591, 0.01571533274119566, 0.15635674638036026, 0, 6300, 2, 6, 10, 0]
  - [64, 1.5714453139360591, 0.015714453139360592, 0.15635683454664512, 0, 6400, 1, 6, 10, 0]
  - [65, 1.5714453139360591, 0.01581033845130938, 0.15634948222745973, 0, 6500, 1, 6, 10, 0]
  - [66, 1.5714453139360591, 0.015714453139527015, 0.15635683454662866, 0, 6600, 1, 6, 10, 0]
  - [67, 2.7775901386654436, 0.0458411186635144, 0.3162502202578723, 0, 6729, 1, 6, 10, 0]
  - [68, 2.7775901386654436, 0.027775922707219215, 0.276366727197619, 0, 6800, 1, 6, 10.01, 0.01]
  - [69, 2.7775901386654436, 0.027775928028631876, 0.27636672666279966, 0, 6900, 1, 6, 10, 0]
  - [70, 2.7775901386654436, 0.03910431232595312, 0.29272943576505545, 0, 7000, 1, 6, 10, 0]
  - [71, 2.7775901386654436, 0.030490494908519374, 0.277411783083659, 0, 7100, 1, 6, 10, 0]
  - [72, 2.7775901386654436, 0.028321629857856922, 0.27635644833535844, 0, 7200, 1, 6, 10, 0]
  - [73, 2.7775901386654436, 0.02777616532427718, 0.2763667028260827, 0, 7300, 1, 6, 10, 0]
  - [74, 2.7775901386654436, 0.03902282039812097, 0.29513105228901393, 0, 7400, 1, 6, 10, 0]
  - [75, 2.7775901386654436, 0.03516173505515449, 0.2852520995089966, 0, 7500, 1, 6, 10, 0]
  - [76, 2.7775901386654436, 0.027775901387798778, 0.27636672934022016, 0, 7600, 1, 6, 10, 0]
  - [77, 2.7775901386654436, 0.02797977928744214, 0.27635358621687905, 0, 7700, 2, 6, 10, 0]
  - [78, 2.7775901386654436, 0.035436431466976025, 0.28096804416646703, 0, 7800, 1, 6, 10, 0]
  - [79, 2.7775901386654436, 0.027885547683925788, 0.2763578626420561, 0, 7900, 2, 6, 10, 0]
  - [80, 2.7775901386654436, 0.027888167310582034, 0.2763577026131431, 0, 8000, 1, 6, 10, 0]
  - [81, 2.7775901386654436, 0.027775901437254166, 0.27636672933524936, 0, 8100, 1, 6, 10, 0]
  - [82, 2.7775901386654436, 0.07419315432892169, 0.4193539244652968, 0, 8200, 1, 6, 10, 0]
  - [83, 2.7775901386654436, 0.03073631692758079, 0.27763599536784045, 0, 8300, 1, 6, 10, 0]
  - [84, 2.7775901386654436, 0.02777592296665092, 0.2763667271715446, 0, 8400, 1, 6, 10, 0]
  - [85, 2.7775901386654436, 0.027776610330087496, 0.2763666581625686, 0, 8500, 1, 6, 10, 0]
  - [86, 2.7775901386654436, 0.041278884826509606, 0.3059702500413295, 0, 8600, 1, 6, 10.01, 0.01]
  - [87, 2.7775901386654436, 0.04057415989540712, 0.30284688435616886, 0, 8700, 2, 6, 10, 0]
  - [88, 2.7775901386654436, 0.04127574951264292, 0.30605713874135665, 0, 8800, 2, 6, 10, 0]
  - [89, 2.7775901386654436, 0.02777810519580012, 0.2763665085563891, 0, 8900, 1, 6, 10, 0]
  - [90, 2.7775901386654436, 0.02777979393582082, 0.2763663408358742, 0, 9000, 1, 6, 10, 0]
  - [91, 2.7775901386654436, 0.027775901880934036, 0.2763667292906575, 0, 9100, 2, 6, 10, 0]
  - [92, 2.7775901386654436, 0.02778054155574765, 0.2763662649365702, 0, 9200, 1, 6, 10, 0]
  - [93, 2.7775901386654436, 0.02820352049426774, 0.27635560067393955, 0, 9300, 2, 6, 10, 0]
  - [94, 2.7775901386654436, 0.03078051528209578, 0.2776109660640134, 0, 9400, 1, 6, 10, 0]
  - [95, 2.7775901386654436, 0.03813582762499208, 0.2882604192752939, 0, 9500, 1, 6, 10, 0]
  - [96, 2.7775901386654436, 0.028654565154409055, 0.2763754042726316, 0, 9600, 1, 6, 10, 0]
  - [97, 2.7775901386654436, 0.0467657200868395, 0.29924610244827105, 0, 9700, 1, 6, 10, 0]
  - [98, 2.7775901386654436, 0.0331947235393917, 0.27797126478359035, 0, 9800, 1, 6, 10, 0]
# checksum fnv1a64 5a246c943cc150f5
