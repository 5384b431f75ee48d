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

rng: 2821357335298523421 4975999478952218917 16609331337451950105 11829598038009507725 13466629167662202817 1933868470834510229 16638830784404285657 6926512612856920113 14962898306450509115 12626368276179682831 1004530359399503879 16908506650774994056 16593465394360506252 5381499198394672724 6960217009057086338 13624285685215515841 18230610963236138427 11879494883581206992 7922080478747808414 9134397228271506807 10013439264427119251 11155892990256245669 7958575805516987132 5536857392629613478 6115848190580974576 7049605672852192587 17921646407710911759 10591132909017822254 3398284310730563786 3400761328748250639 14412747265791759316 7287462321373116151 4221472366994553479 14936317593729136142 15989626769972999490 14675986410814713096 3002127744511025670 3748686682932831221 15091601088128590872 5346796172033893670 13373734992268135276 11509506691156179921 2864123625241495816 1998696980591078542 756829094457256063 1129392477518007668 10991445600196714395 6838890809299762902 475959283109570059 293840761316575183 4761560156935766028 11858328334787611616 12039834059969650286 9733125201580577467 104236229994028076 11787585097421803568 287794621452675042 7236273930697057400 639192159277456048 14092651335746473593 7152221461358260841 12574286304559759065 15420242385023194162 14020322714714513449 846312435008149984 7044956733099659224 7216686803814383195 3128114676502085582 16132372779632953030 15826897345272122874 15504264705005097972 3422214978324764413 17140564652672273596 3490318910178462002 7805057927220056712 13893817366054065198 9368909163467003753 5692402009772231462 3350212530698055761 7969181778277943145 238347576212227266 3597353542203102933 18267703525144584212 17470544201844234158 15552137439895683199 6108423518548299012 3164435102623579071 6640907916154664077 7162450155674185480 11662400643284253563 11580365757722826702 15556225140045800336 7252413580799219465 3746809907820953468 9691606506993406600 4057955497732376151 6008239951117111522 11658227819930089601 4883226743701608759 7969428477348464890 13625644322619682903 11504797556121044472 14310269434587639728 8108893097079900873 11373475997335275243 13285043294509616134 6054741947076748401 6429697670465316040 4178407006486982070 12768269575452106030 17425290596373654053 13127837518997830911 14770332891036000875 14170174009438293103 6764739730760808043 5495873805216522005 7384217588560099905 8058795948038159487 12489159568425061907 15097510607244355087 944075722532174850 13155586461699267649 12962895726392231433 7823303062067103169 13017484878938455433 12210390389844897608 6948246979554450019 4925580930381446287 16696877348377508258 6117656815698144320 12268734325016763712 1445143478930047194 1070511257929813960 7994623500237398283 17062714932544796698 11479039936396291372 17154295057067947429 7221594805585496749 11970628437437942765 1315721745201296745 16838237674187705792 4357086314242994749 5493012840759226789 11097122660639589317 16506613469082923921 4023046592392372571 6931423746101068607 18101820001394942441 1794723289776806989 11828858004440697882 10625102687514066713 12643148434197553865 17584823861699902540 17123046886512985635 6479679169254735507 5829753724609894470 9524561795362351288 959883371226745644 10122732492569804774 2942768756470677630 7809825432052635258 5302274014685082679 15790011060121567976 5058660315781278169 2922164158510490907 3978370818191250177 10079451437291839592 1763946715735082570 4696744580064304662 18426322166520154834 16429682375275915028 1336511605822508800 1441321045026014555 13892098301536911026 3622413447765524800 7468346982398191204 1501996511489180436 6426807444168097214 15985904859312748106 405754960699832240 1713533315777781276 2035455317861309648 8480911173484281417 1523972613126651825 7444143709015874867 180474369754888160 12108643989100783998 17247046725529098710 12044756699351204949 9419979979496090330 6332542364373890207 353316932048242464 5414924184319568966 9300499095550498440 17706927485363036271 6619804720134676538 14077582903661503700 4271617924680613708 15141450014069596445 16328444183746391746 2962961104088674470 16284819525668826585 7343448439400730403 8403508653472273393 1402761519315370914 10803328381758614462 16398313144825125592 3796658723315472535 18122427445471880838 5033357282924095654 9987067414910349667 17728561195769033123 14010107993329558333 13216845683629832569 13694656073291167584 7438286994594455013 12290999320717102591 17157472682206529621 6507782713039273555 12570753203605839840 9933955607691262524 10263572148172368494 18327171701817071160 13631354346686174428 2187746297297840600 845577369648344176 12634868071747671357 11368286375038668390 17881663654678679227 11601976749555716239 968368836380111911 13298665981015506311 16101739923399616770 18119264297723280218 15100049054202428170 1134333908439205175 14786180881038151815 8942747074538568406 149949997548143831 9411869615934534612 14314509769390804766 16831906893213642891 1121185966242818551 2570080419905444649 16570223677298076992 15437115497225554851 12818608789513806027 15636019892533677356 11279488324860433478 5355496325136955532 2265866181591709500 7430607254783713662 11532511995172438187 3778962277609160503 9028629597849096688 10975877374476265149 8158768202309548525 15678255915964590935 15804040228222994924 10484551924610533913 15297610045123468594 14059546597315675276 12381122595391337244 7454976679763803510 14544897323839080612 908185777122264434 3138607697243048518 7311519010440994398 10688381425803167152 737621293460784714 3392561973396342129 13998687310545644032 4613258750050410576 3839300326716090249 16131289501402324274 18103195206500723151 4571636833818631858 12041876940463219646 16111859766762313856 9513432563327890966 17382869861591354541 15692985171001644936 5113963585714422425 17453034733089005869 16264092420972613191 13160063827070496898 2862410142544653497 10328846082811493145 17744291361441506878 13739250358024564638 745994525955075583 7704607817237647864 9447366944004213864 13320711847488882014 8615488657268864909 6758500557114597030 14936037517563866508 4313525609925235568 17559752014452186929 1616051625696404153 443849086490135177 2546308370227950879 7822840419630378309 14146340361859130640 16697820111854016251 12407883530827402833 6844239299120287621 16276476522431206496 7559744271282447230 10211335052088775984 6034888673408679124 9531338240035954977 265
next_genome_id: 10000
next_species_id: 147
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [0, 13, 28], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 12, 26], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 5, 21], [10, 5, 23], [11, 6, 25], [12, 8, 27], [13, 7, 29]]
  splits: [[0, 5, 10], [0, 7, 13], [1, 5, 9], [2, 8, 12], [3, 6, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3900807193944458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5729617193967083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.961969609807866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9761636925597672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.673391515616509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4645528740881117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8995851641964965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5658165653433165, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.639437853567193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.761177340486542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8188189880385905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.083178427006258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2825559546340909, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2697068778483143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5858822313692956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09678673304679308, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6007561491799944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.055102431093076415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.016689814293125216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1030217347957645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46508205193012064, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6061066616898159, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5062261782912342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5271898130651381, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41065133380333935, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0565828268399953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8188189880385905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36504139537233693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8014984932445726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.961969609807866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9761636925597672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7485695231121925, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6007561491799944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05829429150207899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.673391515616509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8076633730245806, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4645528740881117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8995851641964965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8736864871349077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41065133380333935, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.884375470277263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8188189880385905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36504139537233693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8014984932445726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9431364933648676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4980278010255696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9626468787839679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7170384031561385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12379530650196077, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.016689814293125216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7728385598343653, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7870197827721193, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3997375876322853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0521242647322335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41065133380333935, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3900807193944458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.104789831624603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5729617193967083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3579791359305307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.576584587023418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9761636925597672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1731497485379097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.673391515616509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4645528740881117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8995851641964965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5658165653433165, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3900807193944458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5729617193967083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.961969609807866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4112335737009365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.673391515616509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4645528740881117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8995851641964965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9317263490361545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5658165653433165, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.098474992926457, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3339635677200963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8978152621953611, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5729617193967083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8014984932445726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2697068778483143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48424618296503696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31195099438667195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.673391515616509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4645528740881117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5324582741276052, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41065133380333935, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6053652948395213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.059815020487704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8188189880385905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36504139537233693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8014984932445726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5453934142053596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48424618296503696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6007561491799944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.14823475751134305, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6708984639470764, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1030217347957645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6061066616898159, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5062261782912342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9911600689187228, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0775968797018014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.059815020487704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1053269573565938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8188189880385905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36504139537233693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8014984932445726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2697068778483143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48424618296503696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6007561491799944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12379530650196077, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.016689814293125216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9124605777869377, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7444324761526501, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8742770471739822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5062261782912342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41065133380333935, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3900807193944458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7619026378568943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.050277962884636734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2863732289914536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7453436101999458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8723526110770992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9532009675618767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5646797871304011, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.13494749398545913, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4645528740881117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8995851641964965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5658165653433165, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9478650732681013, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.059815020487704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4610985988601528, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36504139537233693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8014984932445726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0314426263271397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2697068778483143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48424618296503696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3767845433761112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7124392480487357, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.016689814293125216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1030217347957645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3706595486218416, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6061066616898159, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3340141344969969, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41065133380333935, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09733847903499648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2572221514641602, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12368686545258334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8014984932445726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2697068778483143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48424618296503696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.47457932777280665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12152087816392698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.016689814293125216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.202291152764051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8831044482195203, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6061066616898159, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5062261782912342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.79213325021224, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9565504684557461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.05379954295035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5336305166961295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46346554831111086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9504925624277509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.025037769047653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18278510640056878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.39081354751276376, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.109196455672817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.480687139248914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.29926579624692273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7855529538584953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7800442099141431, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8554527995217491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3546138568655572, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41171513104573365, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9789799574406659, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.599959795522035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5336305166961295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.882898552689822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9504925624277509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.025037769047653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3466337340437289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.39081354751276376, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9014196709470448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.480687139248914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06710341591631652, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7855529538584953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5510676598297928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8554527995217491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3546138568655572, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41171513104573365, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.400740693770091, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8916294557524505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0819209943607941, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5336305166961295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46346554831111086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9504925624277509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.025037769047653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18278510640056878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9035240036435429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5986283343096725, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.480687139248914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.26557597968333013, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.80262705271081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9806377538007403, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8554527995217491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3546138568655572, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41171513104573365, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9789799574406659, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.96053892766102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3454552211934114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5336305166961295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8651130442834298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.28230620106599, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.025037769047653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3466337340437289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.37828345319359596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2503961376352661, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.480687139248914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5493956607807298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2145315995150026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11333542774029648, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46992642836078446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2327941575582608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15019859801222735, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9789799574406659, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0689198945542784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3454552211934114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5336305166961295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7694407170564262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4413638264303161, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.123720432811696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02786131755255583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4406813358512189, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8046777930848834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.480687139248914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5493956607807298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8200461961482999, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.526892582832859, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5165456111564826, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6811293026463658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2172276244935047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15019859801222735, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9789799574406659, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3454552211934114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6363690056561067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.543286798437776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3626467319769995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.025037769047653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3466337340437289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4406813358512189, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2635230027116522, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.480687139248914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5493956607807298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2145315995150026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11333542774029648, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6811293026463658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.751204614822457, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15019859801222735, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9789799574406659, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9934052256949992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2560875845471945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5336305166961295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46346554831111086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7242212713715628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.025037769047653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08884640335683525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6555736119706557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.39081354751276376, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3902991353587768, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.325230065231676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.29926579624692273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.901304859781656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11333542774029648, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6811293026463658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2327941575582608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6785285117476028, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9789799574406659, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.284567493848289, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.05379954295035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5336305166961295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46346554831111086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9504925624277509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.025037769047653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3466337340437289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.848330110195897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.025640639410085, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.480687139248914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.29926579624692273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2145315995150026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7800442099141431, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6811293026463658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0521233105641754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15019859801222735, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9565504684557461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3454552211934114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5336305166961295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.543286798437776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9504925624277509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7786144075461783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3466337340437289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25411425082099165, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2503961376352661, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.480687139248914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.29926579624692273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.246483235244904, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13154234080192637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11333542774029648, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6811293026463658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3546138568655572, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41171513104573365, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9093369288159865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5851234894794363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37280549244240035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.543286798437776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3626467319769995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.629460376049121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3466337340437289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2711051245994538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7548267559113919, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.425988498121392, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.480687139248914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.40013682203536466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2145315995150026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11333542774029648, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2825586043874243, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9238663806613479, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15019859801222735, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9565504684557461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.05379954295035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5336305166961295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46346554831111086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9504925624277509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4317799035422007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18278510640056878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.39081354751276376, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6726123827899049, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20145784179303872, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.29926579624692273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7855529538584953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9691404743592399, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8554527995217491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9281464321808804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41171513104573365, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1350299729075466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3454552211934114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1686253755885296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.543286798437776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3626467319769995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.025037769047653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3466337340437289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4406813358512189, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2503961376352661, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.480687139248914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7123868105650927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.479799893917799, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11333542774029648, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6811293026463658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2566071196482402, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15019859801222735, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3652625528414122, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9565504684557461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.05379954295035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5336305166961295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.543286798437776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3626467319769995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.025037769047653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18278510640056878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5871625940326988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.109196455672817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.739116009307212, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5493956607807298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2145315995150026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7800442099141431, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8554527995217491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2327941575582608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15019859801222735, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9789799574406659, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3454552211934114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07974724421600365, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8552413870635973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29286690427349904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.025037769047653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3466337340437289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05891009059051644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2503961376352661, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.480687139248914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5493956607807298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2145315995150026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11333542774029648, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7076981648029256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2327941575582608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15019859801222735, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9789799574406659, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3454552211934114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5240741862599922, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.543286798437776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.385182553476542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4577333254264986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.634987717874083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1320066280232533, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2503961376352661, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.480687139248914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5493956607807298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9545023267965245, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11333542774029648, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6811293026463658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4208378881110648, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1892876278216939, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9565504684557461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.05379954295035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5336305166961295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46346554831111086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.845986025524551, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4241686405622582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18278510640056878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.39081354751276376, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.109196455672817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.480687139248914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.29926579624692273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5569833757577722, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7800442099141431, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8554527995217491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3546138568655572, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41171513104573365, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7136879284222284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8302437073652245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3454552211934114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5336305166961295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46346554831111086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9504925624277509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.025037769047653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48610636997070333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4406813358512189, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.109196455672817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5525038139843012, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07396537119631819, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2145315995150026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.34755289521082566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7800442099141431, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6811293026463658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2327941575582608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15019859801222735, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9789799574406659, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3454552211934114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5336305166961295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.543286798437776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3626467319769995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.025037769047653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3466337340437289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7314034556613287, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41008041402748613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7717853848996169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.480687139248914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5493956607807298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1880621185891242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11333542774029648, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6811293026463658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5070740117729821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15019859801222735, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8349219156227927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01552059881898904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0545558251916463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6177829342252799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3985126099584856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4790648748090485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11891982013416173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0312204783851622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5164993652279583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49698337171302814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9758934101950236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.376721055717606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2949107720846043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9051268693127446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.395738531453707, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7883352108730584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3520854053538831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7205346717744912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6219788094155292, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6107129630242154, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8349219156227927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7624233492098333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.793567509778633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8177876426792101, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2364518379965082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5608676788157165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.434326425075828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5953763375413805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6309205183796098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24465246852536104, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7694404579886132, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.5656533808879747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8147069241939748, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34939613185500096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.6268780904329745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7883352108730584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3520854053538831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.749867648338216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3352444552597937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2120723218644216, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8349219156227927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9867733990683156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0545558251916463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6177829342252799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3985126099584856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1953136756994214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11891982013416173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0312204783851622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5164993652279583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49698337171302814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9758934101950236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.872627146324282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2949107720846043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9051268693127446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.395738531453707, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7883352108730584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.007375828245005572, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7205346717744912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.218476755656614, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6107129630242154, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.874304319657792, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5495454615873836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.793567509778633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.622579753079103, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25708325582485847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4790648748090485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11891982013416173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0312204783851622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072873135115581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6128699766635778, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7694404579886132, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.376721055717606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8609132638141918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3977547504386805, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.6268780904329745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5537432683870949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12518876885697905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7205346717744912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5568179711984755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3595036543960021, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.656328938776575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7584293134657163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381678252014135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.622579753079103, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25708325582485847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.824595723509559, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25789924782703566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0312204783851622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7593218780100458, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6128699766635778, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9758934101950236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.376721055717606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2949107720846043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.817011444782052, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.001518913021679, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7883352108730584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32602736961170087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7205346717744912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6219788094155292, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03470305533368595, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8349219156227927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7584293134657163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.793567509778633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6177829342252799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3985126099584856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.18446027869743, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07999132720949986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33860933257841574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072873135115581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24465246852536104, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8340012805452346, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.376721055717606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.870903845459366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7543241230389709, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.063929642154833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7366794092101535, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3520854053538831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2791991745881162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3340957661187813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11032785345612978, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8349219156227927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7584293134657163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1864379652549928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6260730824763672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3985126099584856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0024118721276993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9391527193300531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21660608593542863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6309205183796098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6020485303180791, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1252652736413102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.5656533808879747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1974411389092723, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7818699833166275, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.912101826880311, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7883352108730584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2142171641134612, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.005676927922022, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3352444552597937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.250956011426803, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.270920609154466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7584293134657163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0545558251916463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9613161606771525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2364518379965082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.413067335891282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11891982013416173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1146664346055393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5164993652279583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49698337171302814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.319152493000234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.513209266420197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1912846176541443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3196742863022639, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.6268780904329745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4610846435219404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7907528766279439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.005676927922022, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6219788094155292, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12307994833643576, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8349219156227927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01552059881898904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0545558251916463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6260730824763672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8411886232093557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.313799948654753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11891982013416173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5953763375413805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5164993652279583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6020485303180791, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1252652736413102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9017089617525036, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1974411389092723, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6014669738350977, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.7526418992480295, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7883352108730584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.719545864096891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7205346717744912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6219788094155292, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.250956011426803, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1079345967750225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8361941174080325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0545558251916463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6177829342252799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3985126099584856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4790648748090485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5127089809633815, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0312204783851622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0999260054625735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33585513323441424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9758934101950236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9318326272017963, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8147069241939748, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9051268693127446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.395738531453707, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7883352108730584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12299504025177099, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9854027503419569, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1286122651766832, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42022134036610725, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8349219156227927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5495454615873836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381678252014135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4143303257020314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25708325582485847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4790648748090485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11891982013416173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0312204783851622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5048822076869421, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6128699766635778, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9758934101950236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.161047058012935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2949107720846043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6014081633723907, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.253852686637758, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0412193000075853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.007375828245005572, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7205346717744912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6219788094155292, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03470305533368595, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8349219156227927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8079411494785311, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0545558251916463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6177829342252799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1146371746193537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.313799948654753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6370323985270321, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0312204783851622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.686183161596102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6020485303180791, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1252652736413102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.222518016980075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2949107720846043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7818699833166275, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.71179516401254, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7883352108730584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16302459364463076, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4733848410367152, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5208840963893573, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6107129630242154, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8349219156227927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3118394252260248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.793567509778633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5327137338007637, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3985126099584856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.313799948654753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38747166224767904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.677278295833656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072873135115581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5739897922553043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7694404579886132, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9318326272017963, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.011475907814638, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7818699833166275, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11432117767622674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7883352108730584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3520854053538831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8888873802560063, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12139106263047256, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4769828956237363, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4417967535873575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8069842713116335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.305504308570157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0009348745467737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39027282107789774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6177411722996147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7926459004496531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4687671686962012, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22292019732444102, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6811111949070366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.825923459434093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14641432059322435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20770563695700506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20943198807907712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5553265046003342, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7001461752147922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6592122302369599, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8994771050804435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0461601047042643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7122549108816938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9276339193786789, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6554471855750905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6383753456815844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5519149624082136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4819304408332488, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.4001351333494325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9763608847617766, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.166532753123409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7830978983012677, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22881013298081357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15996130210241638, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6615245483187975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6592122302369599, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03541455320120601, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3534882856946604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.25807942353333835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4090637779994475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9276339193786789, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34627516149272347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7583662645457767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3663695267582745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7395246597192024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2252285543182548, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.4001351333494325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.696583495294147, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.030469391051506124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7830978983012677, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22881013298081357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15996130210241638, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.058923593001308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6592122302369599, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4186733798969824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5263387369225874, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9604440871042683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9486775197778105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5527387618649431, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9767359546553473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34627516149272347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9367769750348443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6728300495020685, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7395246597192024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.4001351333494325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.015408979251250808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12644915536684154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5249612989549584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7856732900881362, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4417967535873575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0585244699781757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4186733798969824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9065687504625757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120451729217447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9486775197778105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4883696514071292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9767359546553473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6554471855750905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9367769750348443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3649947692181916, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2730626711311892, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8230957247443889, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.2320760330258045, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.015408979251250808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12644915536684154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.060683276052511614, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10690691055550926, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7001461752147922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0585244699781757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4186733798969824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0009348745467737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120451729217447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9527215503071473, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.834392256315996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15672455710020505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9367769750348443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5519149624082136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42968262060691326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.4001351333494325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3155107452814213, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.030469391051506124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41387267789672083, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3006441200131603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15996130210241638, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4417967535873575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8069842713116335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.305504308570157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0486327494960324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39027282107789774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12714982752210102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7037012793723638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5511155530349034, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7926459004496531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4687671686962012, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22292019732444102, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8883050266195104, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.825923459434093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14641432059322435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02386377120731431, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20943198807907712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5553265046003342, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4417967535873575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6592122302369599, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8994771050804435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4642505661197284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0461601047042643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22056491639355286, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9486775197778105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8815555266051718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2377939248909304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7290619517668906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5518176280016927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2662593634468204, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.30027800929187987, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7977615583850675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9384693501344812, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.49192953675497153, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11262719861311515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7830978983012677, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22881013298081357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15996130210241638, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7478147121301462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6592122302369599, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.305504308570157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9281076950375604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39027282107789774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9486775197778105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7926459004496531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6363130915649355, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9100072396695436, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7395246597192024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7977615583850675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.825923459434093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11262719861311515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7830978983012677, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35797656103192277, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5553265046003342, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4417967535873575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0585244699781757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.141467453100147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.673806774482789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39027282107789774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9486775197778105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6709573779079776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9582721761158599, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4687671686962012, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5519149624082136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6811111949070366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.825923459434093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8840271542194073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14641432059322435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3646089023049921, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.060683276052511614, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5553265046003342, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4417967535873575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0585244699781757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8994771050804435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.673806774482789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0615194694407448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9486775197778105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2377939248909304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6554471855750905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6383753456815844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5519149624082136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7395246597192024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8053363046475106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.825923459434093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26512808999658055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12644915536684154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1872217781291292, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15996130210241638, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1307062159087695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6592122302369599, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8994771050804435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0461601047042643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120451729217447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9723294933697361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2377939248909304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5067200765759352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6383753456815844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.566470330517153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7395246597192024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8372616987804016, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.825923459434093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11262719861311515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7830978983012677, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22881013298081357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07219353695472847, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.537061425352883, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8307097459772548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3115341880192304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0009348745467737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120451729217447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.518436184411538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5527387618649431, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2014485438259503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34627516149272347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7583662645457767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6728300495020685, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42968262060691326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.4001351333494325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.067798155420559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.030469391051506124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41387267789672083, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.060683276052511614, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2840431363996476, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.704029204437074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8656872545806589, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4186733798969824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40631656490798984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.778516490473813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120451729217447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9486775197778105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9767359546553473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4762887273626504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9367769750348443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5519149624082136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7395246597192024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.2320760330258045, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.015408979251250808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12644915536684154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.060683276052511614, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15996130210241638, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4417967535873575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8069842713116335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.305504308570157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0009348745467737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5579432971263454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6177411722996147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5527387618649431, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.575717341910928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7926459004496531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4687671686962012, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22292019732444102, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6811111949070366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.825923459434093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14641432059322435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41387267789672083, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20943198807907712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24728755940133906, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4417967535873575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6592122302369599, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8994771050804435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6100853113067829, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.502313883739931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120451729217447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9276339193786789, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.197145427241892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34627516149272347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6403277275725194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5519149624082136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42968262060691326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7977615583850675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.825923459434093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48544666662093927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.030469391051506124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41387267789672083, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22881013298081357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.027901667755983295, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4417967535873575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8144794684414586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.163923204470661, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0461601047042643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120451729217447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9486775197778105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.678321894037313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2377939248909304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6554471855750905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6383753456815844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0351898575648617, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5500289506384264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.130632070020086, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.825923459434093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3074621243592176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11262719861311515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7830978983012677, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.674860792799704, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2668430894568326, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.508512167190284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0585244699781757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4186733798969824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.673806774482789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120451729217447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9486775197778105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9767359546553473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0764466906003356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4687671686962012, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5519149624082136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7395246597192024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7255191778362415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.825923459434093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9664715838961881, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20770563695700506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20943198807907712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5553265046003342, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7001461752147922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2404343475688293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.305504308570157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9208871402421446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4224888637618136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120451729217447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9276339193786789, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5527387618649431, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34627516149272347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7583662645457767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5050997563901642, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42968262060691326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0823525977135828, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.4001351333494325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.067798155420559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.030469391051506124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41387267789672083, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08407770937237924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.027901667755983295, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4264772141815016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8069842713116335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.305504308570157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0009348745467737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5973679328812201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6177411722996147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7926459004496531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4687671686962012, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22292019732444102, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6811111949070366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.173103564942428, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14641432059322435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20770563695700506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20943198807907712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5553265046003342, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4417967535873575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6592122302369599, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8994771050804435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.062362833177735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0009348745467737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3055472964909315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9486775197778105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5527387618649431, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4506547543839359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33539878706479376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7583662645457767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5519149624082136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42968262060691326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7977615583850675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.594636079080298, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.030469391051506124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6363966562606511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.060683276052511614, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15972078359890104, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4417967535873575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5047012989925137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.66781492124062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0009348745467737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39027282107789774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6177411722996147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.231754611647841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.054227350932754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.726788688068249, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22292019732444102, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6811111949070366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.825923459434093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6692269682302422, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14641432059322435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20770563695700506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20943198807907712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5553265046003342, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4417967535873575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6592122302369599, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.305504308570157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0461601047042643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39027282107789774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6177411722996147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7926459004496531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4368629830533795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5519149624082136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7395246597192024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7977615583850675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8804087063357648, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3262470264504991, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20770563695700506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22881013298081357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15996130210241638, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6766243531973553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8069842713116335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8994771050804435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48568713434578337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0009348745467737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39027282107789774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6177411722996147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7279085048527874, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2340737077989929, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7365146384987085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9993589997363159, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7395246597192024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7977615583850675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.825923459434093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14641432059322435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20770563695700506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8160302717277449, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15996130210241638, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4127159852093654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5460345853455806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4580566009022444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1117155620916879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08141431909306165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08589137862595475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7360576942809922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5597693686950596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11875867937966342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7169626841843262, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.477822305567198, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6204215641872537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2913858971709724, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48190342379930384, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.266161790267728, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3793689513705805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1508194382961707, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.44600567633166166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8600454156281785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9736407255748084, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.889481920561217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5460345853455806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4580566009022444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1117155620916879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08141431909306165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8807962130183149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7360576942809922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5125603762799292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11875867937966342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7169626841843262, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.477822305567198, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6204215641872537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12073575281212354, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08849625661067007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.784181590846305, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3793689513705805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1508194382961707, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.027061888041826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.609426693267777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9736407255748084, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1379612161254, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5460345853455806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.316193091379208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10600620302838593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08141431909306165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5352427264815209, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7360576942809922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5125603762799292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11875867937966342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7514837076876288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.477822305567198, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6204215641872537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12073575281212354, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48190342379930384, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.277362182436608, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.5594988290318024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8963738709906497, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.32235720822642966, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4678351306432682, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9277461574832172, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2434162377682132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2462737559818673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.367272533557013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7907146367368216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18072584519384938, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28211137023337896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9983585381239293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8518378208431132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7442082521271358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9062778610775929, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9625521330487286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2044550506219602, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2877504748075771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5412650048081897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.731417955631332, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12162502334648229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.949873631085658, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.505006616650107, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9011119939652942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009363353674934793, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6114580810948995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2462737559818673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5110287191035376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7907146367368216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18072584519384938, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28211137023337896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3403878351258496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2597597767076558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7621594339837645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9062778610775929, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5095881620211955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.81236825066207, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35349611576298046, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5412650048081897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.731417955631332, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12162502334648229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.949873631085658, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4773870618437996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9011119939652942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8587977257090915, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2434162377682132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6883205435052666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5110287191035376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3262500642481665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44494581306062386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.99226679470657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9983585381239293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8518378208431132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0234017071535946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32233742208697463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9625521330487286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.813391904264603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2877504748075771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.019136855028292266, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.35882274109736634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.067333036800344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.157747389563247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.505006616650107, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9011119939652942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1081364479136443, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6698843419516893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2462737559818673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.073858356579811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2734252203370027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.262977625683618, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28211137023337896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9983585381239293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8518378208431132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7442082521271358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9062778610775929, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7127495335510022, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2044550506219602, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2877504748075771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5412650048081897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.731417955631332, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.067333036800344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.129244860096397, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.505006616650107, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5924691496418717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009363353674934793, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2434162377682132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2462737559818673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.367272533557013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2734252203370027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18072584519384938, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28211137023337896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9983585381239293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8518378208431132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.652805935506718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9062778610775929, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.610986672983102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2044550506219602, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2877504748075771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.019136855028292266, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.731417955631332, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6731497407049765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.949873631085658, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.7402983048833867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48691970525985395, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009363353674934793, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9249779805154991, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9705887950690182, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5110287191035376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.228007742724328, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.261200392427029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.069105247286077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5418703649109171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46203202713373503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7824128541102028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7388447442926827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9625521330487286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.813391904264603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2877504748075771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2709664064156253, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.959660529069798, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6651874204768393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.949873631085658, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.505006616650107, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9011119939652942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009363353674934793, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4773051927832153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6321226611580255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.073858356579811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.228007742724328, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1352459493190258, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28211137023337896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9983585381239293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8518378208431132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5730079671456609, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2092334361062171, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1217469689637316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.813391904264603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2877504748075771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.019136855028292266, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.959660529069798, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9942159196051663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.535376558330253, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.442023446620647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9011119939652942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42524313438637573, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2434162377682132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.9400081866514705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5110287191035376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.055679251180703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10592691658436441, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2294925313390339, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9983585381239293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.512500899866868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5730079671456609, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6504656153816868, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.024923694246641, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2044550506219602, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.36132110063396694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2567449017372077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.731417955631332, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.067333036800344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.73683609510306, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8245275708802728, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9011119939652942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0813308673999908, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4773051927832153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9705887950690182, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9159582494197285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.228007742724328, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30207185494955824, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28211137023337896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8674714624172855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8518378208431132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0234017071535946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9062778610775929, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9625521330487286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.588931382335389, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3964248636257164, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3735786745313002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.731417955631332, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5928722032791746, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.949873631085658, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.505006616650107, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9011119939652942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009363353674934793, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4773051927832153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2462737559818673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5110287191035376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2734252203370027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.261200392427029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28211137023337896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9983585381239293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7180534355066075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5730079671456609, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8402245597679979, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4545230832377025, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.813391904264603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17219206172427537, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.37547798260663645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.959660529069798, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3448356415982795, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19685428606817124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.505006616650107, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9011119939652942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009363353674934793, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6114580810948995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7056874633905323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5110287191035376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8558676788874426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1891802791895447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06113628635330931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0255327972222892, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7073794815011383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5160725092342824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.17173569757207, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5095881620211955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.782459997077903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.36132110063396694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2709664064156253, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2318051515622797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.067333036800344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.949873631085658, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8245275708802728, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9011119939652942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009363353674934793, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4773051927832153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9705887950690182, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.193633745574712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.101689511339889, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18072584519384938, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28211137023337896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5512144335271271, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8518378208431132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7780812519611551, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9606683643235712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.660919984060991, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.813391904264603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2877504748075771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5412650048081897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.731417955631332, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40492464412553075, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.949873631085658, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.322164592767918, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9011119939652942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009363353674934793, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2434162377682132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4804368416877416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.367272533557013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.228007742724328, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.261200392427029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.069105247286077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9983585381239293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.835081611817273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7442082521271358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9062778610775929, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9625521330487286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2044550506219602, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2877504748075771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4963175832949769, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09272474152456134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12162502334648229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.949873631085658, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.505006616650107, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9011119939652942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009363353674934793, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5772722970542574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8422093788859502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7019830858114395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1831020865339112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8512715035730007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.020034758206510128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20083798123106067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.577116138407683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.064197037004569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2696051518600895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.358175886223127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29009216024568696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.487110444399507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6760336092672303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.4646840549945095, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0284055682273636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2654232135272297, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.479067465269716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12358497248383249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.131508805350013, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8422093788859502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6701103684688743, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1831020865339112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.016995574001352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.020034758206510128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6724506340011405, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5540249992982966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.064197037004569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23135281646917194, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.358175886223127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29009216024568696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.487110444399507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.431246769981637, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.4646840549945095, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7648860671678581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2654232135272297, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.522085071155989, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12358497248383249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.9702061346074395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8422093788859502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7019830858114395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1831020865339112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8512715035730007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.020034758206510128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1026796926004736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.577116138407683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.064197037004569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08300637487803725, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.358175886223127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4076338701122695, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3619320509518746, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.431246769981637, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.196110976712752, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3171222811419938, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29202617955746546, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.479067465269716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45914537149696455, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3944332309809164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8422093788859502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.602828458579959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8442466801507205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.158439537068088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.020034758206510128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5972226924582319, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5540249992982966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.802921824686739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7151020485720896, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.358175886223127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4076338701122695, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.487110444399507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.431246769981637, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.196110976712752, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7484551809887829, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11710240318915305, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.522085071155989, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12358497248383249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.011158566470183, enabled: true}
  - id: 9987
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.9241680100540757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.619112180097237, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7019830858114395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1831020865339112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8512715035730007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.026727019290833248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20083798123106067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.577116138407683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.064197037004569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0099932919763384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.358175886223127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29009216024568696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.487110444399507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6760336092672303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.4646840549945095, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0284055682273636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2654232135272297, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.479067465269716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12358497248383249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5772722970542574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5398046589577359, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7019830858114395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1831020865339112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5573189102404887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.020034758206510128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5747049891463705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7880500152619434, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.064197037004569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2696051518600895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.004751333049352491, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.01761532517587555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6777771579671308, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.431246769981637, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.4646840549945095, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.135510361875072, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2654232135272297, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.522085071155989, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12358497248383249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5772722970542574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8422093788859502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7019830858114395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1831020865339112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5573189102404887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.020034758206510128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8649171890602685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.577116138407683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.064197037004569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2696051518600895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.358175886223127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4076338701122695, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9706535201775641, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.431246769981637, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.871484641026536, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0284055682273636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2654232135272297, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.522085071155989, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12358497248383249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.9125852031165342, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8422093788859502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3314155287494278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1831020865339112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8512715035730007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.020034758206510128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.627357045400065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5540249992982966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.802921824686739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2696051518600895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.358175886223127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4158849773980928, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.487110444399507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6760336092672303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.658805516655643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0284055682273636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07068411489828952, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.479067465269716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12358497248383249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.070399529951005, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3944332309809164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8422093788859502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.602828458579959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1831020865339112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5573189102404887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.020034758206510128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8649171890602685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05939136852822591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.806058401081291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2696051518600895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.124946572850299, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4076338701122695, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9821205140423384, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.431246769981637, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.196110976712752, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.958720635840353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7352649196801062, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0618696226761917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12358497248383249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3944332309809164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5606943990016173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.602828458579959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1831020865339112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5573189102404887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6981358766004706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7886790120886005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5540249992982966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.802921824686739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.255070788939756, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.358175886223127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4076338701122695, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.002119048518279, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.431246769981637, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.196110976712752, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8108158881320591, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29202617955746546, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2465231248708293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08114103139359127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.8418033853964646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8422093788859502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7019830858114395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1831020865339112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.211919442422427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20799900274864394, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20083798123106067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5540249992982966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.802921824686739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2696051518600895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.358175886223127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29009216024568696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.659585960111292, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6760336092672303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.196110976712752, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0284055682273636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29202617955746546, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.522085071155989, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12358497248383249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5772722970542574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.949543728720877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7019830858114395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1831020865339112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8512715035730007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.020034758206510128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0919917870334823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.672740755142158, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6939524078094859, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2696051518600895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.37820877300795686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2829049622497163, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.487110444399507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6760336092672303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.4646840549945095, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0284055682273636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2654232135272297, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49729747687826326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12358497248383249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5772722970542574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6738213672401969, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7019830858114395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1831020865339112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8512715035730007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13216198311351213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15344550879383118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.577116138407683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.064197037004569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2696051518600895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8584581761385683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29009216024568696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8031668859537416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6760336092672303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.4646840549945095, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0284055682273636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.45241876019844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.479067465269716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12358497248383249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5772722970542574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8422093788859502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.602828458579959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7070157572738442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8512715035730007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.020034758206510128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7116126630256339, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1727224865008923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.064197037004569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2696051518600895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.358175886223127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35237503679099813, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.39197879516488965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.431246769981637, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.4646840549945095, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37913874478245235, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29202617955746546, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0153391470246773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6748323563267694, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5063493723096846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8422093788859502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.602828458579959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1831020865339112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8512715035730007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.020034758206510128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8649171890602685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.577116138407683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.064197037004569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2696051518600895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.160042580464285, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29009216024568696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.487110444399507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0322340600893058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.953317527968422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.958720635840353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.504581670616919, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.479067465269716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12358497248383249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5772722970542574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9958373532992806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7019830858114395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1831020865339112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8512715035730007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.020034758206510128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3711351713969776, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.577116138407683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.064197037004569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44755853672763773, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.093616679420351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29009216024568696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.487110444399507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6760336092672303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.4646840549945095, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0284055682273636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2654232135272297, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.479067465269716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3587813609657834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5772722970542574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8422093788859502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7019830858114395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1831020865339112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8512715035730007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5800728102563986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20083798123106067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.452169048152614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.064197037004569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2696051518600895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.358175886223127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.13224612943724348, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.487110444399507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6760336092672303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.4646840549945095, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7825087101946635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2654232135272297, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13419036019899244, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12358497248383249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 25
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911]
    representative:
      id: 9805
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0137355352524953, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3900807193944458, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.7457296719750262, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8188189880385905, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.31597039108519437, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.5729617193967083, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8014984932445726, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.275787602391185, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.14994087319831928, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9761636925597672, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6805695379833786, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6007561491799944, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.16184090847380173, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.806929691020087, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.2790120666253488, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5382696894227927, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.05555844620852185, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.1535454410400026, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2605683003580073, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.3862561928581338, enabled: true}
  - id: 83
    best_fitness: 9.901760528516373
    last_improved: 89
    created: 64
    members: [9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9927, 9928, 9929]
    representative:
      id: 9813
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1327263188853296, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9565504684557461, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.407566605446065, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.05379954295035, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5336305166961295, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.46346554831111086, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9592394746020314, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.9174622402403694, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.18278510640056878, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.39081354751276376, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.109196455672817, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.480687139248914, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.29926579624692273, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.7855529538584953, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.1659753945110191, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7800442099141431, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8554527995217491, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2330141836302801, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.41171513104573365, enabled: true}
  - id: 106
    best_fitness: 9.173092146385407
    last_improved: 95
    created: 73
    members: [9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942]
    representative:
      id: 9890
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.382967322197137, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7584293134657163, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.793567509778633, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7753046638647236, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3985126099584856, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.4790648748090485, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1662303788148227, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7810221869894786, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.072873135115581, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.17507094914563537, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.7694404579886132, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.5656533808879747, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8147069241939748, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7818699833166275, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -6.6268780904329745, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7883352108730584, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2142171641134612, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.3420016068962656, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.3352444552597937, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5815187477922358, enabled: true}
  - id: 121
    best_fitness: 9.33166267013778
    last_improved: 96
    created: 83
    members: [9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9966]
    representative:
      id: 9845
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.4417967535873575, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.6592122302369599, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.0326222281886133, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4473161255272545, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.379475177366756, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7763296104384063, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.46961389575824525, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6554471855750905, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.6383753456815844, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.312533914838104, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6811111949070366, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.8821706675656245, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.825923459434093, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.15496123068994505, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.015408979251250808, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7830978983012677, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0969759843693128, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.7162730573805316, enabled: true}
  - id: 131
    best_fitness: 8.483033559696166
    last_improved: 92
    created: 88
    members: [9967, 9968, 9969]
    representative:
      id: 9863
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.1344191889118591, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.5460345853455806, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.601236153259511, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.0003122643972704, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.08141431909306165, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2328966343200647, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.7360576942809922, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6684346227592204, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5372258683871323, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.982052937244852, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.477822305567198, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6204215641872537, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.2913858971709724, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.48190342379930384, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 4.266161790267728, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.3793689513705805, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.1508194382961707, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.3570016879252572, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.1799136515005035, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9736407255748084, enabled: true}
  - id: 137
    best_fitness: 8.483033559696166
    last_improved: 95
    created: 93
    members: [9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982]
    representative:
      id: 9866
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.2434162377682132, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.6994704109563576, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.367272533557013, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7907146367368216, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.18072584519384938, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.28211137023337896, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9983585381239293, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.318998631143995, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7442082521271358, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9062778610775929, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9625521330487286, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.2044550506219602, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.2877504748075771, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5412650048081897, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.731417955631332, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5515432537978391, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -4.567273487823383, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.505006616650107, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0647662062262155, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.009363353674934793, enabled: true}
  - id: 140
    best_fitness: 3.989422270319028
    last_improved: 97
    created: 95
    members: [9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9888
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.0945337676892737, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8422093788859502, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.602828458579959, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.1831020865339112, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.8512715035730007, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.020034758206510128, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.20083798123106067, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.5540249992982966, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.95544593276153, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2696051518600895, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.0544365703262404, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.29009216024568696, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.343762722393245, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.1177917145554015, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.4646840549945095, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.0284055682273636, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.545499724960079, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.479067465269716, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.12554231524191992, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 145
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9965]
    representative:
      id: 9841
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.535348331004772, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.6592122302369599, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.8994771050804435, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.379475177366756, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7120451729217447, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9486775197778105, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.3674658118954215, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.18815791566472123, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.6383753456815844, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.5519149624082136, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.16127903482888495, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.979735388165099, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8373796297612914, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.1444601715788454, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.2305797153754361, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.060683276052511614, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.10104739141440872, enabled: true}
  - id: 146
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9926]
    representative:
      id: 9926
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9789799574406659, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.3454552211934114, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5240741862599922, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.543286798437776, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.385182553476542, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4577333254264986, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.634987717874083, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.1320066280232533, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.2503961376352661, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.480687139248914, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5493956607807298, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9545023267965245, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.11333542774029648, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6811293026463658, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.4208378881110648, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.1892876278216939, enabled: true}
champion:
  fitness: 10
  generation: 13
  genome:
    id: 1370
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9988441295338903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4178687716369005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6526046012297673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0888709061827186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05926719776917236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2957373547873511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14828058876823796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.29501676178014913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8168570538202993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5591560069243806, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9538617315619322, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.41563148615589984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.369380384564632, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.392942430875779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1020059246482181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23049316042119627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7651019166430835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2897383532469875, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6267202776920853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4907327705071943, enabled: true}
history:
  - [0, 0.9550436630060014, 0.027169470649466322, 0.1344560688573695, 0, 61, 3, 6, 20, 0]
  - [1, 2.4332776570535444, 0.04212969266989451, 0.26469682969592606, 0, 113, 5, 6, 20, 0]
  - [2, 2.4432119412436633, 0.060968739699438876, 0.34882252374363826, 0, 244, 6, 6, 20, 0]
  - [3, 2.4432119412436633, 0.09018261962996464, 0.36960045803228525, 0, 300, 11, 6, 20, 0]
  - [4, 8.677460629166427, 0.8122109165327669, 1.7107210398484411, 0, 430, 8, 6, 20, 0]
  - [5, 8.677460629166427, 0.4872922349327351, 1.4115469327696768, 0, 500, 5, 6, 20, 0]
  - [6, 8.677460629166427, 0.634621696495123, 1.5114966543538992, 0, 600, 3, 6, 20, 0]
  - [7, 8.677460629166427, 0.5371634099364155, 1.3982735644439555, 0, 700, 4, 6, 20.01, 0.01]
  - [8, 8.677460629166427, 0.9080670456078817, 1.7049283143711895, 0, 800, 3, 6, 20, 0]
  - [9, 8.677460629166427, 0.8976699671691121, 1.7848598220425407, 0, 900, 3, 6, 20, 0]
  - [10, 8.677460629166427, 0.5958048170602628, 1.5108104142118952, 0, 1000, 4, 6, 20, 0]
  - [11, 9.579316562654386, 0.9053121439763941, 1.9921035864390002, 0, 1111, 3, 6, 20, 0]
  - [12, 9.579316562654386, 0.784304089563999, 1.8635150309145831, 0, 1200, 4, 6, 20, 0]
  - [13, 10, 0.8198012213707448, 1.9224821223408997, 0, 1370, 4, 6, 20, 0]
  - [14, 10, 0.9157996550256349, 2.071353871865059, 0, 1463, 5, 6, 20, 0]
  - [15, 10, 0.7199522396946979, 1.7195135505896098, 0, 1551, 7, 6, 20, 0]
  - [16, 10, 1.14678570114265, 2.171159372006607, 0, 1635, 7, 6, 20, 0]
  - [17, 10, 1.3035884979276313, 2.6101551258077906, 0, 1732, 7, 6, 20.01, 0.01]
  - [18, 10, 1.3913903052136283, 2.873918921199379, 0, 1830, 7, 6, 20, 0]
  - [19, 10, 1.2814172124813288, 2.4135173715722846, 0, 1957, 5, 6, 20, 0]
  - [20, 10, 1.3747576551102991, 2.522257652521225, 0, 2055, 7, 6, 20, 0]
  - [21, 10, 1.4552549021093037, 2.700683865477598, 0, 2143, 6, 6, 20, 0]
  - [22, 10, 1.2665140643327346, 2.367769724563019, 0, 2242, 7, 6, 20, 0]
  - [23, 10, 1.295463409837158, 2.8105520231869168, 0, 2348, 6, 6, 20, 0]
  - [24, 10, 1.3116759780179186, 2.697466256917058, 0, 2442, 7, 6, 20, 0]
  - [25, 10, 1.229167146902137, 2.4942257998818214, 0, 2512, 5, 6, 20, 0]
  - [26, 10, 1.5816635809674326, 2.859581481553273, 0, 2600, 4, 6, 20, 0]
  - [27, 10, 1.322002869365344, 2.7302705097084585, 0, 2700, 5, 6, 20, 0]
  - [28, 10, 1.1394171573126763, 2.690171022957694, 0, 2800, 5, 6, 20, 0]
  - [29, 10, 1.435497011026925, 3.012880791809288, 0, 2900, 7, 6, 20, 0]
  - [30, 10, 1.7878082685351904, 2.8440453805650736, 0, 3000, 5, 6, 20, 0]
  - [31, 10, 1.8650007430218718, 3.076388208232624, 0, 3100, 3, 6, 20, 0]
  - [32, 10, 1.315017039984763, 2.8353043667498516, 0, 3200, 5, 6, 20, 0]
  - [33, 10, 1.6821823813332029, 2.833228128175129, 0, 3300, 6, 6, 20, 0]
  - [34, 10, 1.7272757333688926, 2.8520204076625535, 0, 3400, 6, 6, 20, 0]
  - [35, 10, 1.4216581808124191, 2.409362533673857, 0, 3500, 5, 6, 20, 0]
  - [36, 10, 1.5417529101411451, 2.491241881103302, 0, 3600, 4, 6, 20, 0]
  - [37, 10, 1.0088534470908601, 2.0437063623535274, 0, 3700, 6, 6, 20, 0]
  - [38, 10, 1.3985148933429121, 2.5168527148476096, 0, 3800, 9, 6, 20, 0]
  - [39, 10, 1.5401000146243797, 2.6509461215450916, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 1.9181580378626157, 3.0539957917604705, 0, 4000, 8, 6, 20, 0]
  - [41, 10, 1.7168046662269745, 2.74837113380031, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 1.5242527529554593, 2.8768302926271114, 0, 4251, 7, 6, 20, 0]
  - [43, 10, 1.0649081976542396, 2.4113935063115424, 0, 4300, 7, 6, 20, 0]
  - [44, 10, 1.3736204026865675, 2.542321298364966, 0, 4400, 6, 6, 20, 0]
  - [45, 10, 1.6737113601078781, 2.770010808205473, 0, 4500, 9, 6, 20, 0]
  - [46, 10, 1.665305203517427, 2.717037133639441, 0, 4600, 7, 6, 20, 0]
  - [47, 10, 1.720583871290782, 2.9412530930094802, 0, 4700, 7, 6, 20, 0]
  - [48, 10, 1.9281936119994187, 2.899360983570254, 0, 4800, 7, 6, 20, 0]
  - [49, 10, 1.9138353082701332, 3.066655983677507, 0, 4900, 6, 6, 20, 0]
  - [50, 10, 1.6093265201744942, 3.077693727155235, 0, 5000, 6, 6, 20, 0]
  - [51, 10, 1.5738601063736735, 2.8885922978565444, 0, 5100, 7, 6, 20, 0]
  - [52, 10, 1.676535226425203, 2.8396055510342073, 0, 5200, 7, 6, 20, 0]
  - [53, 10, 1.5414902664895294, 2.756387353830193, 0, 5300, 9, 6, 20, 0]
  - [54, 10, 1.507907490413083, 2.5850553709029422, 0, 5400, 9, 6, 20, 0]
  - [55, 10, 1.6651817249828047, 2.9036439488311285, 0, 5507, 5, 6, 20, 0]
  - [56, 10, 1.1098702032842203, 2.356575983728104, 0, 5600, 7, 6, 20, 0]
  - [57, 10, 1.7112691291091635, 2.9140884527018054, 0, 5700, 9, 6, 20, 0]
  - [58, 10, 2.0704574732983625, 3.300247285224266, 0, 5800, 8, 6, 20, 0]
  - [59, 10, 1.195414007958702, 2.8225655566150203, 0, 5900, 5, 6, 20, 0]
  - [60, 10, 1.5316177823237729, 2.858481898987493, 0, 6000, 7, 6, 20, 0]
  - [61, 10, 1.8690906902718825, 3.052740520377007, 0, 6100, 6, 6, 20, 0]
  - [62, 10, 1.8789650924960128, 3.31452445876474, 0, 6200, 7, 6, 20, 0]
  - [63, 10, 1.5139261291119148, 2.806402976510378, 0, 6300, 5, 6, 20, 0]
  - [64, 10, 1.9157104750324216, 3.3412517980597873, 0, 6400, 6, 6, 20, 0]
  - [65, 10, 1.9491863879459828, 3.112900045787269, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 1.415249273401935, 2.67532707627977, 0, 6600, 10, 6, 20, 0]
  - [67, 10, 1.3647003636057897, 2.607314481818831, 0, 6700, 11, 6, 20, 0]
  - [68, 10, 1.349787123916158, 2.7307889120453197, 0, 6800, 9, 6, 20, 0]
  - [69, 10, 1.2283511321396816, 2.405877520144069, 0, 6900, 11, 6, 20, 0]
  - [70, 10, 1.8208998086499781, 2.768895338275047, 0, 7000, 8, 6, 20, 0]
  - [71, 10, 1.628319484268244, 2.6565944615197155, 0, 7103, 8, 6, 20, 0]
  - [72, 10, 2.068958472619067, 3.156875721977695, 0, 7200, 7, 6, 20, 0]
  - [73, 10, 2.1884698178607453, 3.319997588661584, 0, 7300, 8, 6, 20.01, 0.01]
  - [74, 10, 1.4901975332223598, 2.720465833653946, 0, 7400, 8, 6, 19.96, 0.02]
  - [75, 10, 1.8490107421537834, 3.0083537225126142, 0, 7500, 5, 6, 20, 0]
  - [76, 10, 1.5424451255190121, 2.9016940393028787, 0, 7600, 7, 6, 20, 0]
  - [77, 10, 1.601884883096836, 2.7993356718242306, 0, 7700, 9, 6, 20, 0]
  - [78, 10, 1.8492081525022248, 2.9755341213969944, 0, 7800, 9, 6, 20, 0]
  - [79, 10, 1.9197499344660278, 2.9863485438978565, 0, 7900, 8, 6, 20, 0]
  - [80, 10, 1.6474463287924248, 2.736890242601845, 0, 8000, 9, 6, 20, 0]
  - [81, 10, 2.034664729677697, 3.0436622807111213, 0, 8100, 9, 6, 20, 0]
  - [82, 10, 2.452170687571928, 3.3944792093432796, 0, 8200, 7, 6, 20.01, 0.01]
  - [83, 10, 1.4905125103700578, 2.616596327660089, 0, 8300, 8, 6, 20, 0]
  - [84, 10, 1.6629495948147843, 2.795668419804544, 0, 8400, 9, 6, 20, 0]
  - [85, 10, 2.1671023405869314, 3.230733849836588, 0, 8500, 11, 6, 20, 0]
  - [86, 10, 1.9575658726228442, 3.0246652281803645, 0, 8600, 10, 6, 20, 0]
  - [87, 10, 1.7557137146677184, 2.9249023885451306, 0, 8700, 12, 6, 20, 0]
  - [88, 10, 1.9130906407170927, 3.0993802782779785, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 1.686115302493592, 2.8891440743895394, 0, 8900, 11, 6, 20, 0]
  - [90, 10, 1.6542947058600705, 2.750250978830301, 0, 9000, 11, 6, 20, 0]
  - [91, 10, 2.207721029980108, 2.9146692432363173, 0, 9100, 10, 6, 20, 0]
  - [92, 10, 1.8912841719321676, 2.8522720330336986, 0, 9200, 9, 6, 20, 0]
  - [93, 10, 1.9935191430438888, 2.982209087199033, 0, 9301, 7, 6, 20, 0]
  - [94, 10, 1.7254513546081203, 3.052052183985563, 0, 9400, 9, 6, 20, 0]
  - [95, 10, 2.3352394470366744, 3.32264015214714, 0, 9500, 8, 6, 20, 0]
  - [96, 10, 1.5672690367798432, 2.9486948448931742, 0, 9600, 8, 6, 20.01, 0.01]
  - [97, 10, 1.6967960361121326, 2.8189335364287333, 0, 9700, 10, 6, 20, 0]
  - [98, 10, 1.5320143766568106, 2.571291457567323, 0, 9800, 10, 6, 20, 0]
# checksum fnv1a64 ea2c5c908f156d8f
