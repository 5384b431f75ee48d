taugait_checkpoint: 1
generation: 99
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

rng: 8209820338748888738 16603604486553599191 3471354018837057215 6896674649174498400 10621325458813559147 1770238678052924090 10920797173956514405 10547984464046929324 14189395077046191875 1614392719405274147 9772016366795736437 1877653287494435735 18068981940651926579 16227140900101601289 13670216533418759706 17600933843897141977 17345652345733200905 4903781238373710594 12596428851099946902 15270072579047197747 11205435450402387344 13322392130554728434 16202030764182668470 3105495367748281234 10507209522448726592 7565333172901317627 7969253795693723554 10031514036971772669 3958355217584724771 17342377654693395895 3193018438744648851 5487187123605895989 13981906545147149030 570658289086931160 2958626944383522315 7706789056638156334 500359961282328234 13752751125715725325 14919406368503294746 9759460394646397944 7285335543283727148 9617817663955891755 1347846736062522102 14704736648355094884 18092927320939587031 1157706576944135935 4958546610273735955 2617374941450990698 12999697916795722039 17384537170145550382 210975208517090438 16711691243308650974 592023984847406688 5411936562816738073 17486695491597912939 9772105776237313551 15542296143408884177 8732997074446851191 14180333173335817603 8420863570851737448 8410791120510284299 13680184894701821177 5843462221394199235 10566762616065335437 2860789733116173780 16250961157726818679 5806802468328297492 8840383151011643416 17835165319428837543 2309960268748861271 9393037098598507633 15893432651656999117 7969590015927833625 7530248764405773665 3916280196344069033 16270502806100263919 10180512503294076394 10522554859419137957 4523738340808034300 5772782853857057543 44630098052314260 2614295756153323449 7779514379283679586 1173728558310167578 16746260751241645430 15167564763290807034 11886110281005550718 15584319525536539794 17043428639379910609 6045993043580064840 6873421012739144559 13463030531121727805 6847011983351728059 4629545699598422472 16296275196030108135 11800400457062144872 12600386651010941619 15315663978698677283 11288092934977290547 14548059539005169883 14187553700442588767 3935715209489503198 3082521437075582854 13631589327742320266 6561779984922650116 13404602386005349532 5787175953581002274 5387871439676537808 5347542226543161849 16066668936779237996 14836761123920282249 2271311463671171190 2456495171423542771 17422224681309332347 7179957215014403928 9800858131612653238 2161746823168159406 17036856116816236888 16010593969965837789 1840660478894964444 241507891342506978 11856248369538998891 7628785680996525133 4081240206435114312 15969828730792170196 9679834596165690615 13549100762545884705 14263637456315284806 3948391497631886414 11761867261013695369 1771209578180914136 11609856929578695043 15984935188492733657 14874485181552833646 9896555710207642482 14208722411834254222 3017853114747498449 2694064993537447165 6669231811258420698 4920082615035379394 10011536921615546756 185012336636425178 15542117807892643412 3987076498661451545 16539266641972483479 11163137100191101457 3369988710895065181 8884648509576913580 2267929930346645371 17731385927711330921 3927080256278475508 11628056992897020872 13423438936560695253 17957819442659264986 2163734976411850939 12959825890554698238 13507910683531830639 8066727639261092250 6041322863738614779 12115789623804472306 12287197608372970968 10692047762912822895 12334866927193717769 3830575585043247602 16335485589353163307 5752844734102161542 8834099721733752529 6689426214756260483 14770408244111249033 2293065162539631362 9449310727395564134 3994789034051114498 3723197529813596420 4758384792533374505 10864470905599563328 13616579124373159822 16327946564507157668 2453240285626353577 6348903567389702009 3430451341862235941 11418096724506749669 2370759769237253155 16099985285667084338 7544044428515812010 7321341049526570923 2587937241261559730 5422917043844731831 6327156627586271433 14547207522457609274 16759632227861685748 15275370770395865629 2881342466087638299 14340189176770152426 17374377907211631316 12543739716612298555 3247090965693449834 6047113387295604257 5508573885054129096 2012067506966534320 5084134904077278968 16145494761056492834 17026050384075435404 5613348399791602588 8411383857702288323 15401468383102689979 9379348797315613772 14930216603930824753 17703657639573881438 4125769140538705809 14342892363307476048 171008969122432630 9376876657484176683 10734905880055556589 2761902660300077847 15553439095115233352 13481579033765288357 14091707490584974153 6534976451058155176 16535729031548419794 17482173913732572043 15949752412900301021 2437609632280986099 9419434329966891608 17873428271938634637 6772196663240698778 985769271056822616 7691211517267461530 5090682625742220575 3603051679377610291 16604195461991154334 9692831310183748313 7916406658375053407 12837898133495122754 3991939148090120628 6373314266639782845 5438247694436653461 12007101418853569888 7471804329122325098 6306942803041304141 12379575400487235571 10595615289311838003 6884082397015770346 13582883887164638192 3035941955337336748 6063212084825665273 3404427317405479447 3602968382957066734 11129287236006821170 1042809408634820887 3042652928309024997 16776114176272551288 3416177511597426807 6493633693221058011 16565323724945055106 9039422592218594626 5503733333284816317 6662325750209251906 4829036735186898939 12279929298498413979 862210048818426581 1382370470352237727 1321415278481424303 11317131917480413986 10577254213002517129 17519031553841575835 8979050894506470508 2870995213062011066 481761551607574017 13427180846707558093 17235697472507191946 18280210179840022690 12151012974701006049 1962628719138756257 15682427638229918960 3781201427842044409 13464108253072819685 12134907381629419277 8190786075258673941 6691337141912917824 7907527229506604527 10545537128714216120 17351095996570887626 13922812400830241871 3736334041406355692 11907725062773233651 17460882022537858181 10474969208989873547 12802919713044341705 1777580145578651372 10751858732737273753 13230770372945603929 13004178997391011601 1291479221029034369 15363586311226358176 16778804892403200155 16952895185184655706 8501435256662396696 13260455630367004684 8737294989031549951 826747395966096725 5309471574304797638 15613103144788274146 9890486814948666592 3483517156086204252 5667170633542493590 12332651070442936365 3784222624799496486 7909395807876436401 12329660402224923486 17113149202714312921 1817499014216367257 15719831144971080367 58
next_genome_id: 10000
next_species_id: 160
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [0, 13, 28], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 12, 26], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 11, 24], [9, 5, 21], [10, 6, 23], [11, 6, 25], [12, 8, 27], [13, 7, 29]]
  splits: [[0, 6, 10], [0, 7, 13], [2, 8, 12], [4, 5, 9], [4, 6, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03264004727133646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0809402656518684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.001591703707368733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5280311527368591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1809689386431215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.004751333049352491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5284782491178679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11620243973666211, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0809402656518684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8618037350967347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3552273638137025, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.34615079332246174, enabled: true}
  - id: 9902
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
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03264004727133646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1766739224737712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48774085168389525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6452585161761956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9569269678918644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.627357045400065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03264004727133646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.43266197045669186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0809402656518684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5704793763844267, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.24694969086319002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41653916132309154, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1291163441473724, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6406355523206622, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06502635191552972, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2779985813162854, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8857651076687966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0020294069538640547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4563466216779988, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.561656182753013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16989358215072725, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06472305677704748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03264004727133646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6986805390658448, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15714863732158332, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4203572198084333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05939136852822591, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.00395068167967628, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7834476684278907, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9821205140423384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2789755979711996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.588865202896526, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.170616918470599, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7425023560820516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4087234315046766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4892862053275453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.819153830182717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36315668850126503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.388735951030381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2870317550915091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3233591907677131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7220561182655969, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.8035820004173075, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0781124131400778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19026749937807452, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.250034159642734, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09996435813471309, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12036891321276194, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7288509906614836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5786053677285279, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7861023341258084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.48789465038192464, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06597767256462866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2183099970477843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1532068280192913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4892862053275453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.394801646004817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2724687856072405, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.388735951030381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2870317550915091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0415298255746936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6458179412939289, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.720605168891005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0781124131400778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27201055876414804, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.250034159642734, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09996435813471309, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6053603090939899, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6749454361511897, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5786053677285279, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.966606668598974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.34902021188937654, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05667125306894551, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5347709278939798, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1532068280192913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4892862053275453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4718683811604114, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10869526401038065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.7478939615433635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2351525289090186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8344849091620063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7220561182655969, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.720605168891005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15799189723371698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25266538203569744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.250034159642734, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09996435813471309, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12036891321276194, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7288509906614836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5786053677285279, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4348426290524623, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.34902021188937654, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5534900790566484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5347709278939798, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4087234315046766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4892862053275453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6716857926225153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6115556026837886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.461407964161612, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9063554159088854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8344849091620063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7220561182655969, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.761995071166766, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4913916584137247, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6879129916305217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.250034159642734, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09996435813471309, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12036891321276194, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0886349560678652, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5786053677285279, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3218243112233619, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.34902021188937654, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4578654623221736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3722577268869687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4087234315046766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.37820877300795686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.678872990618486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6113458647238396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.388735951030381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2870317550915091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3233591907677131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7220561182655969, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.702375157282458, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0781124131400778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9326732804921208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5841524643856252, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09996435813471309, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3418867363860388, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6749454361511897, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7137863201178343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.114511416307268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13781733760379516, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06597767256462866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6680244589157954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2187966716853493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4892862053275453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6716857926225153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6113458647238396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.388735951030381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.004873728817185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3233591907677131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7220561182655969, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.720605168891005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0781124131400778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.268636259254035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.250034159642734, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09996435813471309, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.21509163703676593, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3692008781860996, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.945762903917479, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27486327755458606, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8671741339500116, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39197879516488965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7425023560820516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1532068280192913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8485731752952601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6716857926225153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1183015268151002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.939983334873318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2870317550915091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9151781945414662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7220561182655969, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 6.7570279659409405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1375615845645933, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19026749937807452, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7554721586724653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3120266145779764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1325151759217651, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3309692360141803, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5786053677285279, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.114511416307268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6523951317644998, enabled: true}
  - id: 9912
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.088119058771943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6700138969761988, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.063161378473408, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5063603041798599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6768584096579247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9806377538007403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.009375365380595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.084571614824889, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3233591907677131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7220561182655969, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.522384204561894, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4913916584137247, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19026749937807452, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.250034159642734, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09996435813471309, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29652183460014664, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7288509906614836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5786053677285279, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3218243112233619, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13781733760379516, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5534900790566484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7425023560820516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4087234315046766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4892862053275453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6716857926225153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7816430548897565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.388735951030381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2870317550915091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5013125756352614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013384674931626983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.720605168891005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0781124131400778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9326732804921208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.250034159642734, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09996435813471309, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3418867363860388, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6749454361511897, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8138017562104788, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.114511416307268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21898389786035682, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9714992261330178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9239732477086027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.630652322410845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40631656490798984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9464338146694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5182282212180225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8401056362261383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.117706858572777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.572436013773587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2145717660172095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.36283419834377584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.362459229751846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1505198839712736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8393529703718072, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.984021544367266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0149953722699134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4822960473759428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.183114602062322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5826008371541285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9675795690735887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.286572546258103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2179023094330654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.486587435079856, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6519323331336122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6307272561649766, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2145717660172095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9103843235427441, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14917780227968785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.605796349669423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8315363580707391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1973342093377126, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.793458402280216, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.984021544367266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.998607239314894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4508286887172286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02661224752125879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0942770191812103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4076338701122695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.874335738818705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.815681084515649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3164354016065833, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.572436013773587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6396438913920632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2145717660172095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6457585539829402, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5429640760049979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.108013662446325, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6317845197956795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1555570823139176, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.514269822693431, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7310552945424824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3946698597008875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1927336975137948, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10378172989328927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.325241734505572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.11897688998626, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4076338701122695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8749312003484837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.815681084515649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.234154268763326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.4023155039406703, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6396438913920632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4139351364701247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7266777825719106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7351546622215057, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5195621408614847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.11649076318913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6317845197956795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7966296097461902, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9028627397303821, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9714992261330178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5155140472990205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3093907914762746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40631656490798984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9464338146694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5182282212180225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8401056362261383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.959278631879846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.572436013773587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5917162776849196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2145717660172095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.004794157852248793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45309507370462887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.362459229751846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9719105495918918, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8393529703718072, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12843382714157126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4822960473759428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02661224752125879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9675795690735887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.417031971632054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6519323331336122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.572436013773587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.4529741467947286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6457585539829402, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5429640760049979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.108013662446325, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9555207882916579, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.228627487648693, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.636527266585634, enabled: true}
  - id: 9920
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.984021544367266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4822960473759428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02661224752125879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9675795690735887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2721411263177647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8204951621504395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8401056362261383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6519323331336122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.038854023889991, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.015518475081402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6457585539829402, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5429640760049979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.108013662446325, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1505198839712736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5117330134589937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.793458402280216, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9714992261330178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0149953722699134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.630652322410845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7268514181575454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2158151160714135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6674252077332308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.501536638700518, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3432644084378529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.572436013773587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.58219038692016, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1661594444578642, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6902645782554646, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14917780227968785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.362459229751846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3488669206357304, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8393529703718072, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7762264608629934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3103328222945418, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.630652322410845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40631656490798984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9464338146694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.11897688998626, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4076338701122695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.9206703738647897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.117706858572777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.115867203773109, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6993438568968493, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7218151140834754, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5195621408614847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.11649076318913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.5871263581888275, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.641629149369717, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.164574361619109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0149953722699134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5626719012695303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18012889812282096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2158151160714135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6674252077332308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7654510094821485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.815681084515649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.234154268763326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.7786663805848035, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6115160259192731, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4139351364701247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1661594444578642, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2863991718223084, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.62789617743172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.11649076318913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8315363580707391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7966296097461902, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0392410351353547, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.961106644340357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0149953722699134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5626719012695303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7268514181575454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2158151160714135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5543455239266357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2179023094330654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.0303137143093934, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3432644084378529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.47842505682838665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.079177488430141, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1661594444578642, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7937147430825142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09769117899695767, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.605796349669423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8315363580707391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7318254598450129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1761542450604425, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6194449881447293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4822960473759428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02661224752125879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.7154502985128435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.635027409207209, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1319907890570455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0515656781884477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.6499182024240735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6519323331336122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.572436013773587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2145717660172095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6457585539829402, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5429640760049979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06837354378893279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1505198839712736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6203345635320126, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.793458402280216, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7310552945424824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.239407180742776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1927336975137948, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10378172989328927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8459375164628784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.11897688998626, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4076338701122695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.874335738818705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.815681084515649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9395668908335462, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.7786663805848035, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6396438913920632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4139351364701247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8528831982534187, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2421656827573353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9019543270404695, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.165579716602703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.986823767835194, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7966296097461902, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5984419090212305, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.027214424179966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0149953722699134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0216403345811607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7268514181575454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.1150723819241275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.11897688998626, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6674252077332308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.874335738818705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.815681084515649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3432644084378529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.7786663805848035, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6396438913920632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4139351364701247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3496528135423629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2421656827573353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5195621408614847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.605796349669423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8315363580707391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6137139855891274, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.975170211458345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6441112360148802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2870946446160307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7268514181575454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.717554135336172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2158151160714135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6674252077332308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2179023094330654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8401056362261383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2593081110145019, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.572436013773587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.079177488430141, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6366579409178181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8825233646363628, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14917780227968785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.362459229751846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.476391112228289, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3616894455157476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8393529703718072, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45995102853674363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4822960473759428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02661224752125879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.2618591611181085, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9675795690735887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2565171436606573, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.874335738818705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.085917763891177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.234154268763326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.001412724446411, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2145717660172095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.030357861560038613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2421656827573353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5429640760049979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.108013662446325, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6317845197956795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1357307983969982, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.793458402280216, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9714992261330178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0149953722699134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5626719012695303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3205193483407215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9464338146694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4072445628706873, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6674252077332308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.863192126637064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.407159214668952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3432644084378529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.572436013773587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2145717660172095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6563731449227583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9412270762528476, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14917780227968785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0860461639810632, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2615220167253456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8393529703718072, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9714992261330178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6599951580030554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.630652322410845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40631656490798984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.047489232712986, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5182282212180225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2498656033015227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8401056362261383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.117706858572777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.572436013773587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2145717660172095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.36283419834377584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.362459229751846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1505198839712736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8393529703718072, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.164574361619109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0149953722699134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1149195496184365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10378172989328927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.345886254963042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2158151160714135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6674252077332308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2179023094330654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.501536638700518, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3432644084378529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.7786663805848035, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6396438913920632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.079177488430141, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1661594444578642, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2421656827573353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.33057976419824175, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.605796349669423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.382892602783471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7966296097461902, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1044295814582847, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04265650523057718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9239732477086027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4896587266219825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7545365057757747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9464338146694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9675795690735887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8401056362261383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7422590819495478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.050017183022913, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.433663502842485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5433378622415906, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6457585539829402, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5429640760049979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.362459229751846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1505198839712736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5117330134589937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8393529703718072, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3597940840908445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.239407180742776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.630652322410845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10378172989328927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9464338146694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.11897688998626, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4076338701122695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.874335738818705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.05295953331562, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.117706858572777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.222376315217891, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6396438913920632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2234816224170526, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7266777825719106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6744926102951709, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0169768067108476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.593167468459586, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7966296097461902, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8393529703718072, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8648045629186254, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.02475456028821932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.630652322410845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10378172989328927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9464338146694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5182282212180225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8401056362261383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.234154268763326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.466370689022218, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2145717660172095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.44050218208139336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4577141490379294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.36283419834377584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.11649076318913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1505198839712736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7966296097461902, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.641629149369717, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.508190520330839, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262600618844052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2087632475992185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.62292760757619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.491355568857749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2785944433942543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46203202713373503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.149562208421063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.880252628989044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.055781677020036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6189486613760584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0479960964530641, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49362544131089514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6434336216555566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.6095495416286703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17048214669854533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0234365202242413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.057082112075547586, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9558633080631225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262600618844052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5261582211280442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.540523158190828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.491355568857749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8097337165728978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5729730573406855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.149562208421063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1020762490199325, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.055781677020036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1500263169937204, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8942927554088005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49362544131089514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6434336216555566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.6095495416286703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17048214669854533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0234365202242413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5481525442725012, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7893190928533453, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262600618844052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5261582211280442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21094867926106697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.491355568857749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7350826166072665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9412380229758215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.1452306062720155, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1020762490199325, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.3922017788956875, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6189486613760584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0479960964530641, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5554252894083904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49362544131089514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5711184044578919, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.590479878653035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.012359877183643203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0234365202242413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4308041955325772, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9558633080631225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262600618844052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2087632475992185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.62292760757619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.491355568857749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2785944433942543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46203202713373503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.835757586418833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.880252628989044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.974411803857501, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5088486425410917, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9947609052203604, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6580614560172697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6434336216555566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.9395195611099036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17048214669854533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0234365202242413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.11260605441956348, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23199298660171358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0496945853648367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.6238208669061684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0553379037650004, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4213017847895166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7533740669281785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8025249266220744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9318407384012156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9711417692135407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7305199039918533, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.834701091749876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.36118671670981367, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.513409322323119, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.542318160193539, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4579974567716613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9718890177318567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32904519931645415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1440359433719272, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8497184532735222, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5930272924467495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5716463453737504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38719021989641056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4165511438546752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15524989081724894, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.45100562621931833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5700026818849089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5368974326642793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1311030829168955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.289366392331698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.750158881078654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8276643156868073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4879893246024936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.672230960623007, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.01562565199708088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6693576275640347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9631789996311317, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9196745718119455, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9612839272803468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.588915531846252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2518256090306173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9722026231498768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5809620495304826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7823778053295385, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4528704937324721, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8175568759504341, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7388539490667783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.125776331664095, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.551233695934877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3282924407947234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3630936074866828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8807057006771113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2353635706241883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9592936734043587, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3222312142852752, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7108050624211549, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0397002663097747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0311281232622462, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09996348707308939, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.02056058361183477, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5799954074371412, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.7623606453666447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1769625044363115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8840419148493783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.252181170509755, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6733449284242999, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18510061604507672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.569625384616171, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7671736407914342, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.5509695113022826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4696274484601783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43148465122988433, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8138761451763029, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5800780214737276, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.250199554420863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1962210685424997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48016266920412165, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6408333256451084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.018110231455107, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.472272046647447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0502290572480268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8207032209715306, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6574560930175105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2877118559791514, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1606245983234702, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7177985080215583, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9657383866637976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09540396925564232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1469194508059246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25145884430237775, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20130708334701108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07579789327884365, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7297937145314435, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12582361115945817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8584899762909428, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5693803115861478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6311990383971405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7232324535440184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24443196291357805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5364112632343148, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.380645981239365, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4540550910828638, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4956258478841726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5038610820700566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.014956465585212575, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14658823607396415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.863925586239834, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8601813281649062, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6718723675900404, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0773256052389155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.420545972073806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.536662394256675, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.968252292155733, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17153260262977832, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9411590622028227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.075844667382767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.992110601704467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.997526414116841, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5214667747639694, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22527180788394352, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6381620837481545, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.485824910241293, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7324786290738303, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.072896220555567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.203108232536651, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.033525601694328, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1036362493527645, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17029494311710897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45210398472082236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7180495437137592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7667878910522117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6771170601965667, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07613523252316068, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.684057058144341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1548240405961385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6282326375033378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.108851818113972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1726242631486614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9878143395925738, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3057298831269362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4397904110351763, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.1454868180564866, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6728086992322464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9962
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06349670784334205, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06858414561249748, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5872954841428578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8796024449438841, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0654407428776724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.036941835853023686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.194627973730727, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5033694857854658, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5860910439352286, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4699035679018972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1656609630481403, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4986278623330491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5598703679025374, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1685147635563935, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25380513453570586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1923286075328523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1606135463189045, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5104495068296124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7739092841183173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.528524447519373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.675203218553298, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7368781137235203, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.414570959955867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1065589261231543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0809956690405123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7958623653010797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11035866270808437, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1436487613745958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29098059353772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8557232679587942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.991049595976808, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5998236583585292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7825246535548163, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31063128698278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.535671474718802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2958968502799807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33340469903880465, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3868531391660771, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8029035338507003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2250654254176898, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.266759415509472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0104281316862046, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3480543256720436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5374396717425203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4222577899755247, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0513406250144057, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.390939074421834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3231365139748903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12406803065989216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.1578171953590153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.606014252994151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3308206582385893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.025463866106873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.476793140713572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.829619046154808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.1646965870883825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.33755808011543836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5337507113334523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.748285050459466, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.183281835661675, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06123955755506072, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.657352064802979, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9860703714687715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0723480229892064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8298097962202042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8165129583256481, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8812199613210348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40322619156206857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3698401379346965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2265279111654973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.707138599984903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.459895935269321, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.434035633682233, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41072672802487564, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.45266596584443364, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2890842013844626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7550514595453164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5868196228326019, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8896363788259993, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.607092737770194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37985912789441745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4083343601212026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.617415708125761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4955357726831666, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15684695403440357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08736863006135076, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.521673143519738, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0326727973479168, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9586229208744028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9420399418022822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.053996595294615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18747733043525705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5138057314004265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2988173910058556, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.631561390454606, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29383655741230785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4356326016055314, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.152873412324828, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2972948601563643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11411374219764303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6481120901824236, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8019427467995629, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.47132724883077426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5752283113608376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.860558880042565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7082548621660578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6709573779079776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5996903073259867, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.42661844108498537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.775942975879945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.19076095856590558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4656019034569432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8809116514632853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24780110046172643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9808398231820483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5636652577645784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.35344639561401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41404638001286653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8579201894446666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1693080975710768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5122953182673112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5996903073259867, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.342318027691182, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18180316463540744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.39748875536892836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1189024286111529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8809116514632853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7878935313338806, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.351432699886519, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.35344639561401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38506065046316973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6709573779079776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9058975252511727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4656019034569432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7577545513471382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04718891902039879, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.35344639561401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.142955524044516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8882531169702097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9297892943058899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1713493687337293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.561869427298355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8809116514632853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02512636815714875, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.35344639561401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6101544622827175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5709494006677545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6709573779079776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5996903073259867, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2867405215845735, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4656019034569432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8809116514632853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5542505765902712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.35344639561401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17748102099613305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.407640391232384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4656019034569432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8809116514632853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7147170344385718, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4021929128470674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.35344639561401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6627311646074467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.318585475068784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05884388301658494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5996903073259867, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09965558767337757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0022995588946833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4656019034569432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9709992190218772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1950060109055358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.35344639561401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8398147782137468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9192960589764252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33485513979251147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.118235776612037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3733944410596327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.929399690206594, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6232814751225533, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3676358847440797, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.35344639561401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33298039279335956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1308345731687333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6709573779079776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5996903073259867, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2173824958564716, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4656019034569432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7007536560601948, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2121245232922186, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.35344639561401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.548512918846662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4555293318669082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6709573779079776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5996903073259867, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.4608335486930395, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7934999521697776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.35436845694874064, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8224203701936238, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7219457723747507, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29073232417902806, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.35344639561401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.228571231929293, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0360997145130448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5996903073259867, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4656019034569432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.180431611917087, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8315417256292972, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5352500531565365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34082637641194435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7298437782822182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6709573779079776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3607952256692677, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.818646980743196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.925186783971714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0015744116264436725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4656019034569432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8809116514632853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1483559460027428, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9781189103141288, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.247804102531297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8176608726819827, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9741782144504344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6776294418230083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6709573779079776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.804355241793043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4656019034569432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6568336993361248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.021461107926187, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.35344639561401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2579797395990733, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33448480766792765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3429710494236096, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8949280820909664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4656019034569432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1765691325664047, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8809116514632853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.680637197575332, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.427740926005378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5542818570687025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.35344639561401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8367524083332625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6709573779079776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7683940842201418, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.827515670078223, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6058628756122648, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8809116514632853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3154316565591821, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5163761758287664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.35344639561401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.784615118882963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6709573779079776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5996903073259867, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6636583198364081, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4656019034569432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6915339872603162, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2649755307513384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1908498860812697, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8222904478973465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.35344639561401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3741927775513225, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8045897536795154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5996903073259867, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.40258088759125277, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18760683395592403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3456529466929814, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48811819343522167, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.226415618060296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8185252500496987, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6709573779079776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5996903073259867, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4656019034569432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6379674134251572, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4513624342994196, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7118595811756623, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0464168296359737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6709573779079776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5996903073259867, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1513863409323792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4656019034569432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0074197298342003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8809116514632853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1948440294602498, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.35344639561401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.395269944914486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6894284063900906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6709573779079776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2986420206544627, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7857286456925936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.169970057034352, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4656019034569432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2769800117013674, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.943215431340437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6098907580548314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7820052149825787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.751237749744554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6709573779079776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5996903073259867, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7714231990213195, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4656019034569432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8809116514632853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3387949706459512, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5908049669518003, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5861737614736784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.130785032242184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.058387298551835, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17795511773779826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1129697404972974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4656019034569432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1431612903439254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8809116514632853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 30
    created: 0
    members: [9900, 9901, 9902, 9903, 9904]
    representative:
      id: 9800
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.03264004727133646, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.0809402656518684, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 103
    best_fitness: 10
    last_improved: 84
    created: 70
    members: [9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913]
    representative:
      id: 9848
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
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3748971022104305, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7425023560820516, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.4087234315046766, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4892862053275453, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.6716857926225153, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.1223513775385947, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.25789924782703566, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.2870317550915091, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1576479528551034, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7220561182655969, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 5.720605168891005, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.0781124131400778, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.19026749937807452, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0344308782330727, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2942552602973154, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.12036891321276194, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.047502532028179, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5786053677285279, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.114511416307268, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.13781733760379516, enabled: true}
  - id: 131
    best_fitness: 10
    last_improved: 87
    created: 87
    members: [9914, 9915, 9916, 9917, 9918, 9920, 9921, 9922, 9923, 9924, 9926, 9927, 9929, 9930, 9931, 9933, 9934, 9935, 9960]
    representative:
      id: 9881
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.269608898596487, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.239407180742776, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.630652322410845, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.02661224752125879, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.1209768361819425, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4076338701122695, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.874335738818705, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.8401056362261383, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.234154268763326, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 3.7786663805848035, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6396438913920632, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.4139351364701247, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.23057655401658972, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.1073655888442469, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5195621408614847, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.11649076318913, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.336489199611076, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5655288104520515, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.8393529703718072, enabled: true}
  - id: 141
    best_fitness: 3.6334940612252127
    last_improved: 98
    created: 90
    members: [9938, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977]
    representative:
      id: 9871
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.266283293733706, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7268514181575454, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8081091619629078, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.7996488314357368, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 5.824397581581099, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.9762094490704332, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.24728755940133906, enabled: true}
  - id: 154
    best_fitness: 10
    last_improved: 98
    created: 97
    members: [9928, 9932, 9999]
    representative:
      id: 9868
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
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.01656857380243, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.5566420218204569, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1478571905123363, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.5029617973805705, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5945438190769327, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.201019753235549, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.158072761146526, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 4.331563077857199, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0594303002252097, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.11335703323059537, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.4316121876752552, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.073146787850339, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.14917780227968785, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0618050405862347, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8343207282053139, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.927120735519495, enabled: true}
  - id: 157
    best_fitness: 3.4929044219195564
    last_improved: 98
    created: 98
    members: [9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998]
    representative:
      id: 9866
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.35344639561401, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6709573779079776, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.5996903073259867, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4656019034569432, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.8809116514632853, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 158
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9919, 9925]
    representative:
      id: 9919
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.12843382714157126, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.4822960473759428, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.02661224752125879, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.9675795690735887, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 4.417031971632054, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6519323331336122, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 4.572436013773587, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 3.4529741467947286, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6457585539829402, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5429640760049979, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.108013662446325, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.9555207882916579, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.228627487648693, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.636527266585634, enabled: true}
  - id: 159
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9936, 9937, 9939]
    representative:
      id: 9936
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.508190520330839, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.4262600618844052, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.2087632475992185, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.62292760757619, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.491355568857749, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.2785944433942543, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.46203202713373503, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 4.149562208421063, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.880252628989044, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 5.055781677020036, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6189486613760584, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0479960964530641, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.49362544131089514, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6434336216555566, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.6095495416286703, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.17048214669854533, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.0234365202242413, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.057082112075547586, enabled: true}
champion:
  fitness: 10
  generation: 30
  genome:
    id: 3020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03264004727133646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0809402656518684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
history:
  - [0, 0.6056562956385017, 0.008317207713088675, 0.062079683612386444, 0, 17, 3, 6, 20, 0]
  - [1, 1.0698121284582507, 0.03723547756149719, 0.1720618909871151, 0, 117, 5, 6, 20, 0]
  - [2, 1.0698121284582507, 0.02774247333070777, 0.1439896353338974, 0, 200, 5, 6, 20, 0]
  - [3, 1.879016230625392, 0.04540845020692662, 0.23330252227732212, 0, 366, 3, 6, 20, 0]
  - [4, 2.91630703513041, 0.09000310547579388, 0.4130454192760674, 0, 421, 3, 6, 20, 0]
  - [5, 2.91630703513041, 0.03863016475507559, 0.29520013020425245, 0, 500, 7, 6, 20, 0]
  - [6, 2.91630703513041, 0.05669740160542459, 0.3322108014429376, 0, 600, 10, 6, 20, 0]
  - [7, 4.5375218334604615, 0.27538485031373944, 0.8829207753821269, 0, 720, 5, 6, 20, 0]
  - [8, 9.528906098752225, 0.383335809608146, 1.2999185410389082, 0, 858, 6, 6, 20, 0]
  - [9, 9.595291117395108, 0.6611328942127751, 1.7474401652269589, 0, 950, 3, 6, 20, 0]
  - [10, 9.595291117395108, 0.36185351638298846, 1.2001587167650323, 0, 1023, 3, 6, 20, 0]
  - [11, 9.595291117395108, 0.48662659747087106, 1.5332495689692227, 0, 1100, 5, 6, 20, 0]
  - [12, 9.595291117395108, 0.42474629626323074, 1.4026230541972395, 0, 1269, 4, 6, 20, 0]
  - [13, 9.595291117395108, 0.6644633636391656, 1.766011993867471, 0, 1300, 5, 6, 20, 0]
  - [14, 9.595291117395108, 0.33762830014506134, 1.4142273410567006, 0, 1400, 9, 6, 20, 0]
  - [15, 8.859523739362588, 0.7980987366016368, 1.950097448106015, 0, 1502, 4, 6, 20, 0]
  - [16, 8.859523739362588, 0.7422564108541378, 1.8724369572653599, 0, 1636, 3, 6, 20, 0]
  - [17, 8.859523739362588, 0.7702316722779575, 1.854796805708205, 0, 1722, 4, 6, 20, 0]
  - [18, 9.075010956939273, 1.1119891344057518, 2.369978873990369, 0, 1876, 6, 6, 20, 0]
  - [19, 9.075010956939273, 0.8630499780568839, 2.1931837366375064, 0, 1939, 5, 6, 20, 0]
  - [20, 9.075010956939273, 0.681571722433209, 1.7756639362469215, 0, 2039, 5, 6, 20, 0]
  - [21, 9.075010956939273, 0.9456258774841959, 1.9756929671239436, 0, 2125, 6, 6, 20, 0]
  - [22, 9.2477107170793, 0.7786187928524282, 2.019635906950719, 0, 2211, 6, 6, 20, 0]
  - [23, 9.2477107170793, 0.4946685144348516, 1.6956892770639236, 0, 2300, 7, 6, 20, 0]
  - [24, 9.2477107170793, 0.5946441945511451, 1.874303275111971, 0, 2400, 5, 6, 20, 0]
  - [25, 9.2477107170793, 0.46681704039118493, 1.6831168336039444, 0, 2500, 8, 6, 20, 0]
  - [26, 9.2477107170793, 0.9281307155321246, 2.090225814328515, 0, 2600, 5, 6, 20.01, 0.01]
  - [27, 9.2477107170793, 0.6062141993857775, 1.73897674948627, 0, 2700, 6, 6, 20, 0]
  - [28, 9.2477107170793, 0.6841678466133035, 1.8119647574239226, 0, 2800, 4, 6, 20, 0]
  - [29, 9.2477107170793, 0.889265321585481, 2.143787177701161, 0, 2900, 4, 6, 20, 0]
  - [30, 10, 0.7286423695630845, 1.9490770054836957, 0, 3020, 6, 6, 20, 0]
  - [31, 10, 0.839704198625455, 1.874790178420208, 0, 3100, 7, 6, 20, 0]
  - [32, 10, 0.8231674326047415, 1.8502825177130227, 0, 3200, 6, 6, 20, 0]
  - [33, 10, 0.8674459796919384, 2.1354040025798815, 0, 3300, 6, 6, 20, 0]
  - [34, 10, 1.0835411766779022, 2.0702034095056048, 0, 3434, 5, 6, 20, 0]
  - [35, 10, 1.0181101124871927, 2.1207981896309103, 0, 3500, 7, 6, 20, 0]
  - [36, 10, 0.7003909992480559, 1.8494846606074982, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 0.6127572752916924, 1.6525806554666111, 0, 3700, 5, 6, 20, 0]
  - [38, 10, 1.001487042842352, 2.2558439865606412, 0, 3800, 5, 6, 20, 0]
  - [39, 10, 0.70431973920778, 2.0959448350585053, 0, 3900, 9, 6, 20, 0]
  - [40, 10, 0.924033830789146, 2.3043997783464505, 0, 4000, 7, 6, 20, 0]
  - [41, 10, 0.835589332338342, 2.1392363212755052, 0, 4100, 6, 6, 20, 0]
  - [42, 10, 1.0878903058730887, 2.5036520964932714, 0, 4200, 7, 6, 20, 0]
  - [43, 10, 1.0829534896021378, 2.4301498879471013, 0, 4300, 5, 6, 20, 0]
  - [44, 10, 0.7794145323169398, 1.961675399039595, 0, 4400, 5, 6, 20, 0]
  - [45, 10, 1.096617763177059, 2.3717110414024125, 0, 4500, 5, 6, 20, 0]
  - [46, 10, 1.4016281714635284, 2.512981839218721, 0, 4600, 6, 6, 20, 0]
  - [47, 10, 1.428807891636302, 2.755092755646612, 0, 4700, 8, 6, 20, 0]
  - [48, 10, 1.6872964180934666, 2.9559395120557506, 0, 4800, 8, 6, 20, 0]
  - [49, 10, 1.1790605799603642, 2.5231978421598766, 0, 4900, 6, 6, 20.01, 0.01]
  - [50, 10, 1.2751216172587179, 2.3769996168075123, 0, 5000, 5, 6, 20, 0]
  - [51, 10, 1.1413168197725383, 2.369833488430827, 0, 5100, 7, 6, 20, 0]
  - [52, 10, 1.405422664203038, 2.577553112164435, 0, 5200, 6, 6, 20, 0]
  - [53, 10, 0.9303969975058998, 2.072329798748585, 0, 5300, 8, 6, 20, 0]
  - [54, 10, 1.4584521996151465, 2.472324203567504, 0, 5400, 8, 6, 20, 0]
  - [55, 10, 1.2663910184494385, 2.700608087239758, 0, 5500, 11, 6, 20, 0]
  - [56, 10, 1.5442670569893557, 3.1070096131524894, 0, 5600, 9, 6, 20, 0]
  - [57, 10, 1.4330166390115628, 3.016980707204446, 0, 5700, 7, 6, 20, 0]
  - [58, 10, 1.4862774769573226, 3.038076967157833, 0, 5800, 8, 6, 20, 0]
  - [59, 10, 1.6082962668592058, 2.91741537388194, 0, 5900, 7, 6, 20, 0]
  - [60, 10, 1.338123902314764, 2.7288339210410437, 0, 6000, 6, 6, 20, 0]
  - [61, 10, 0.9969214040041254, 2.3371214686594266, 0, 6100, 6, 6, 20, 0]
  - [62, 10, 1.197580762098064, 2.650357856645608, 0, 6200, 8, 6, 20, 0]
  - [63, 10, 1.0455650729533306, 2.2664757579919534, 0, 6300, 8, 6, 20, 0]
  - [64, 10, 1.4283653599991208, 2.6238534777745404, 0, 6400, 7, 6, 20, 0]
  - [65, 10, 1.4438653653397222, 2.90233921513384, 0, 6500, 7, 6, 20.01, 0.01]
  - [66, 10, 1.6534691255883354, 2.94801545406109, 0, 6600, 6, 6, 20, 0]
  - [67, 10, 1.3529928344541438, 2.765083127357478, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 0.9698389285405591, 2.516981422382894, 0, 6800, 8, 6, 20, 0]
  - [69, 10, 0.9299650257467775, 2.4935116849931567, 0, 6900, 8, 6, 20, 0]
  - [70, 10, 1.3765670713058509, 2.8168669365932044, 0, 7000, 8, 6, 20, 0]
  - [71, 10, 1.1636314383729025, 2.325664340049809, 0, 7100, 8, 6, 20, 0]
  - [72, 10, 1.3739390428830505, 2.7419660751044703, 0, 7200, 7, 6, 20, 0]
  - [73, 10, 1.5427498005045812, 3.077157096379984, 0, 7300, 7, 6, 20, 0]
  - [74, 10, 1.1491951625014236, 2.6398234904633227, 0, 7400, 6, 6, 20, 0]
  - [75, 10, 1.220897159351248, 2.43976005388609, 0, 7500, 8, 6, 20, 0]
  - [76, 10, 1.4445628810108095, 2.8045043103491527, 0, 7600, 6, 6, 20, 0]
  - [77, 10, 1.172606624016069, 2.5679315975933963, 0, 7700, 7, 6, 20, 0]
  - [78, 10, 1.1190082009817741, 2.2322942199239977, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 1.1119521320505341, 2.302135698374595, 0, 7900, 4, 6, 20, 0]
  - [80, 10, 1.3412251827702932, 2.628463104421217, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 1.3938520640880663, 2.4951528506855487, 0, 8100, 10, 6, 20.01, 0.01]
  - [82, 10, 0.7581281409714474, 2.229035573600019, 0, 8200, 7, 6, 20, 0]
  - [83, 10, 1.0880506548170776, 2.4211093447042584, 0, 8300, 4, 6, 20, 0]
  - [84, 10, 1.4867590475468397, 2.910569186058628, 0, 8400, 8, 6, 20, 0]
  - [85, 10, 0.9740469423070411, 2.299028152855629, 0, 8500, 6, 6, 20, 0]
  - [86, 10, 1.0319289670611886, 2.359925091493843, 0, 8600, 5, 6, 20, 0]
  - [87, 10, 1.3794166020491938, 2.5995263164951146, 0, 8700, 7, 6, 20, 0]
  - [88, 10, 1.2137494963835567, 2.6354860984233, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 0.8650854097312677, 2.2810002503819335, 0, 8900, 11, 6, 20, 0]
  - [90, 10, 2.1272034431066893, 3.1894394904892045, 0, 9000, 8, 6, 20, 0]
  - [91, 10, 1.5075769180771923, 3.065415098882972, 0, 9100, 8, 6, 20, 0]
  - [92, 10, 1.5693092810606735, 3.0033510938835777, 0, 9200, 8, 6, 20, 0]
  - [93, 10, 1.7660644413261082, 3.2979075206044817, 0, 9300, 10, 6, 20, 0]
  - [94, 10, 1.8445385135390517, 3.163855933811698, 0, 9400, 9, 6, 20, 0]
  - [95, 10, 1.3297274262360452, 2.797132822464253, 0, 9500, 7, 6, 20.01, 0.01]
  - [96, 10, 1.5451472458783864, 2.962407103271767, 0, 9600, 7, 6, 20, 0]
  - [97, 10, 1.2063433321154167, 2.7059857219316186, 0, 9700, 7, 6, 20, 0]
  - [98, 10, 1.7238353257660333, 2.8148097353384154, 0, 9800, 8, 6, 20, 0]
# checksum fnv1a64 1649ed1fb7732644
