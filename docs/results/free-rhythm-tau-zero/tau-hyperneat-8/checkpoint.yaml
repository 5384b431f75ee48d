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

rng: 2821357335298523421 4975999478952218917 16609331337451950105 11829598038009507725 13466629167662202817 1933868470834510229 16638830784404285657 6926512612856920113 14962898306450509115 12626368276179682831 1004530359399503879 16908506650774994056 16593465394360506252 5381499198394672724 6960217009057086338 13624285685215515841 18230610963236138427 11879494883581206992 7922080478747808414 9134397228271506807 10013439264427119251 11155892990256245669 7958575805516987132 5536857392629613478 6115848190580974576 7049605672852192587 17921646407710911759 10591132909017822254 3398284310730563786 3400761328748250639 14412747265791759316 7287462321373116151 4221472366994553479 14936317593729136142 15989626769972999490 14675986410814713096 3002127744511025670 3748686682932831221 15091601088128590872 5346796172033893670 13373734992268135276 11509506691156179921 2864123625241495816 1998696980591078542 756829094457256063 1129392477518007668 10991445600196714395 6838890809299762902 475959283109570059 293840761316575183 4761560156935766028 11858328334787611616 12039834059969650286 9733125201580577467 104236229994028076 11787585097421803568 287794621452675042 7236273930697057400 639192159277456048 14092651335746473593 7152221461358260841 12574286304559759065 15420242385023194162 14020322714714513449 846312435008149984 7044956733099659224 7216686803814383195 3128114676502085582 16132372779632953030 15826897345272122874 15504264705005097972 3422214978324764413 17140564652672273596 3490318910178462002 7805057927220056712 13893817366054065198 9368909163467003753 5692402009772231462 3350212530698055761 7969181778277943145 238347576212227266 3597353542203102933 18267703525144584212 17470544201844234158 15552137439895683199 6108423518548299012 3164435102623579071 6640907916154664077 7162450155674185480 11662400643284253563 11580365757722826702 15556225140045800336 7252413580799219465 3746809907820953468 9691606506993406600 4057955497732376151 6008239951117111522 11658227819930089601 4883226743701608759 7969428477348464890 13625644322619682903 11504797556121044472 14310269434587639728 8108893097079900873 11373475997335275243 13285043294509616134 6054741947076748401 6429697670465316040 4178407006486982070 12768269575452106030 17425290596373654053 13127837518997830911 14770332891036000875 14170174009438293103 6764739730760808043 5495873805216522005 7384217588560099905 8058795948038159487 12489159568425061907 15097510607244355087 944075722532174850 13155586461699267649 12962895726392231433 7823303062067103169 13017484878938455433 12210390389844897608 6948246979554450019 4925580930381446287 16696877348377508258 6117656815698144320 12268734325016763712 1445143478930047194 1070511257929813960 7994623500237398283 17062714932544796698 11479039936396291372 17154295057067947429 7221594805585496749 11970628437437942765 1315721745201296745 16838237674187705792 4357086314242994749 5493012840759226789 11097122660639589317 16506613469082923921 4023046592392372571 6931423746101068607 18101820001394942441 1794723289776806989 11828858004440697882 10625102687514066713 12643148434197553865 17584823861699902540 17123046886512985635 6479679169254735507 5829753724609894470 9524561795362351288 959883371226745644 10122732492569804774 2942768756470677630 7809825432052635258 5302274014685082679 15790011060121567976 5058660315781278169 2922164158510490907 3978370818191250177 10079451437291839592 1763946715735082570 4696744580064304662 18426322166520154834 16429682375275915028 1336511605822508800 1441321045026014555 13892098301536911026 3622413447765524800 7468346982398191204 1501996511489180436 6426807444168097214 15985904859312748106 405754960699832240 1713533315777781276 2035455317861309648 8480911173484281417 1523972613126651825 7444143709015874867 180474369754888160 12108643989100783998 17247046725529098710 12044756699351204949 9419979979496090330 6332542364373890207 353316932048242464 5414924184319568966 9300499095550498440 17706927485363036271 6619804720134676538 14077582903661503700 4271617924680613708 15141450014069596445 16328444183746391746 2962961104088674470 16284819525668826585 7343448439400730403 8403508653472273393 1402761519315370914 10803328381758614462 16398313144825125592 3796658723315472535 18122427445471880838 5033357282924095654 9987067414910349667 17728561195769033123 14010107993329558333 13216845683629832569 13694656073291167584 7438286994594455013 12290999320717102591 17157472682206529621 6507782713039273555 12570753203605839840 9933955607691262524 10263572148172368494 18327171701817071160 13631354346686174428 2187746297297840600 845577369648344176 12634868071747671357 11368286375038668390 17881663654678679227 11601976749555716239 968368836380111911 13298665981015506311 16101739923399616770 18119264297723280218 15100049054202428170 1134333908439205175 14786180881038151815 8942747074538568406 149949997548143831 9411869615934534612 14314509769390804766 16831906893213642891 1121185966242818551 2570080419905444649 16570223677298076992 15437115497225554851 12818608789513806027 15636019892533677356 11279488324860433478 5355496325136955532 2265866181591709500 7430607254783713662 11532511995172438187 3778962277609160503 9028629597849096688 10975877374476265149 8158768202309548525 15678255915964590935 15804040228222994924 10484551924610533913 15297610045123468594 14059546597315675276 12381122595391337244 7454976679763803510 14544897323839080612 908185777122264434 3138607697243048518 7311519010440994398 10688381425803167152 737621293460784714 3392561973396342129 13998687310545644032 4613258750050410576 3839300326716090249 16131289501402324274 18103195206500723151 4571636833818631858 12041876940463219646 16111859766762313856 9513432563327890966 17382869861591354541 15692985171001644936 5113963585714422425 17453034733089005869 16264092420972613191 13160063827070496898 2862410142544653497 10328846082811493145 17744291361441506878 13739250358024564638 745994525955075583 7704607817237647864 9447366944004213864 13320711847488882014 8615488657268864909 6758500557114597030 14936037517563866508 4313525609925235568 17559752014452186929 1616051625696404153 443849086490135177 2546308370227950879 7822840419630378309 14146340361859130640 16697820111854016251 12407883530827402833 6844239299120287621 16276476522431206496 7559744271282447230 10211335052088775984 6034888673408679124 9531338240035954977 119
next_genome_id: 10100
next_species_id: 152
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 12, 26], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [4, 11, 24], [9, 7, 21], [10, 6, 23], [11, 5, 25], [12, 8, 27]]
  splits: [[2, 8, 12], [3, 7, 9], [4, 5, 11], [4, 6, 10]]
genomes:
  - id: 10000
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9471320112781791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0617557264493547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6810760545065939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8060700239412828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4735541851047651, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5055216263844475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17515498889408398, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01579278297265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9589276450637447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5631655547496046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7842653668324164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2357689841298574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7663594112562504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06812483443158085, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5084814493404115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7241218986884791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8442633855688512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6265932839632296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5797526307207308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.109494324125638, enabled: true}
  - id: 10001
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9471320112781791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1780379804254988, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6810760545065939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8060700239412828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14337101014336595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5055216263844475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005758132188219328, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9217565488961696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6587819027022936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5631655547496046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8451831740200797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.369187043242744, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6791198577912119, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06812483443158085, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5084814493404115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7241218986884791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8442633855688512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4852975295300057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5797526307207308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8378319079764718, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9471320112781791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4387844200831383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6810760545065939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1924570732575726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4735541851047651, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22450416408126228, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17515498889408398, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01579278297265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9589276450637447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5631655547496046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.56116034011815, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8502428354795644, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9115834712455884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12731625541212666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5084814493404115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7241218986884791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8442633855688512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0542245037931943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5797526307207308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.109494324125638, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9471320112781791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0617557264493547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9317263490361545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1924570732575726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0142688347250397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22450416408126228, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08634404990163908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01579278297265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9589276450637447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9112934402408193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.56116034011815, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08252282657734833, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6061097029199721, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6726681623793762, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1327854352886084, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7241218986884791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2348714459464447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1647316026635273, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5611563953269381, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.109494324125638, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9471320112781791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3081057162576633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.829103258896265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38240190653903205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.381395724793931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02629708826005761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17515498889408398, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01579278297265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9589276450637447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5631655547496046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9638228231661127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4881705962171894, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4133734496703183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25292245455135787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5907825234660169, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5834765874555572, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08483538252788048, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0542245037931943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5611563953269381, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.109494324125638, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9471320112781791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7793256469690061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.829103258896265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1924570732575726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7256358961996878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02629708826005761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.30355943981255606, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01579278297265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9589276450637447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5631655547496046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7842653668324164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8502428354795644, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6061097029199721, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08516406974085483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5084814493404115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7241218986884791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4372468155100393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.495807445624645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6242231650657755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5468054404333638, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9471320112781791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.775849458780675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6810760545065939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38240190653903205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2601073497329174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5055216263844475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08634404990163908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01579278297265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9589276450637447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4306667333057623, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7842653668324164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2357689841298574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6061097029199721, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8497483046025733, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5084814493404115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9589703864084286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8442633855688512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.527730051250316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5611563953269381, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.34292324168895516, enabled: true}
  - id: 10007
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
      - {innovation: 0, source: 0, target: 5, weight: -0.10057259572397337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31829111488512685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6056974526279542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1924570732575726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7453436101999458, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22450416408126228, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8723526110770992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0387555079705406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9589276450637447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5631655547496046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.56116034011815, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38782846726734577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7663594112562504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.13494749398545913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5084814493404115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7241218986884791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0652226974300782, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0542245037931943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6242231650657755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.109494324125638, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9356909127678612, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0617557264493547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6056974526279542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1924570732575726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0142688347250397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02629708826005761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08634404990163908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.07610961773252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9589276450637447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9112934402408193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.56116034011815, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21897572004293586, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06987514329444611, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25292245455135787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9110569531684737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.017620232189082707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2348714459464447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.99251955886929, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5611563953269381, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5468054404333638, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9471320112781791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09733847903499648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.829103258896265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05600125688653751, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4735541851047651, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5150253490849779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17515498889408398, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01579278297265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9589276450637447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5631655547496046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7842653668324164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9764196568867521, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12152087816392698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6726681623793762, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4092120313721249, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4699348682132386, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2348714459464447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0542245037931943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5611563953269381, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3122789081412174, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9471320112781791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0617557264493547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6810760545065939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2599097713695977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4735541851047651, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8451333806364935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17515498889408398, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01579278297265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9589276450637447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5631655547496046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7842653668324164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9014196709470448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7663594112562504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6846239111286272, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5084814493404115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7241218986884791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4065311534793549, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6265932839632296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5797526307207308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.109494324125638, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2644661406287425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1266767391526504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6810760545065939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7779485725308387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4735541851047651, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5055216263844475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17515498889408398, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01579278297265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9589276450637447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5631655547496046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2969758229631956, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7463371054930017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7663594112562504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.26557597968333013, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.49140735048809686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7241218986884791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9806377538007403, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6265932839632296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5797526307207308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.109494324125638, enabled: true}
  - id: 10012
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9471320112781791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0617557264493547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8055148640900579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8060700239412828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4735541851047651, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.546330409926916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09481445798307453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01579278297265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9589276450637447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5631655547496046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.49876245746052705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2357689841298574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7663594112562504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06812483443158085, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5084814493404115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7241218986884791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8442633855688512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4153904096776482, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6242231650657755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.109494324125638, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9471320112781791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.775849458780675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13730163725162736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38240190653903205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0142688347250397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19985683035859259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.007626955448322356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9171101192086069, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3334226966600293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9112934402408193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7842653668324164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9972289812964362, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6061097029199721, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25292245455135787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5165715498017711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14121584317064217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.16833873746974143, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1647316026635273, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.545589862262182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5468054404333638, enabled: true}
  - id: 10014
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9471320112781791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0617557264493547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6056974526279542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1924570732575726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5762926740647423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22450416408126228, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17515498889408398, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01579278297265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9589276450637447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5631655547496046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.56116034011815, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2635230027116522, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7663594112562504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6726681623793762, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5084814493404115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7241218986884791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0652226974300782, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0542245037931943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10581270780157936, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.109494324125638, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9471320112781791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.775849458780675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9137597640026771, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6037819823444384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4735541851047651, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5055216263844475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7247695105070757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01579278297265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3944077824643086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.408119570537321, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7842653668324164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5828503235703297, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5722766157368404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06812483443158085, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5978302134351272, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7241218986884791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2348714459464447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1647316026635273, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5611563953269381, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6785285117476028, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.514236533049676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6264771178911697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6962421212635821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10542564947750664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.878016364345159, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6579596313172393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29852347716792005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.00493657584575341, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.592999823390191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.493593007218472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.205898967829311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5397369673531144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6136685533322337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0057003124576283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17026630619874156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.48142654811451424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12483174316670886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06848682150464352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9357186346176428, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.024378360268463517, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.029892684382667123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6264771178911697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2200880989129548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17547347275873587, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4292326975027956, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6579596313172393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36961441103906045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.00493657584575341, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.51103261705264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3455734805395432, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.613547742173989, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6232927836158466, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05665505659774661, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0057003124576283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1272025396904444, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37805716787821675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12483174316670886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06848682150464352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9493673454697764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6001382406611039, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.514236533049676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6264771178911697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6962421212635821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10542564947750664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.878016364345159, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.092548457167358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29852347716792005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2513599373472279, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.592999823390191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.493593007218472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0691996711375387, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5397369673531144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05665505659774661, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0057003124576283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7977820580713568, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40589767999756576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12483174316670886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06848682150464352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9357186346176428, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.024378360268463517, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9597819980321618, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4287539788057293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6962421212635821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8657573811914818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9783985248929947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.092548457167358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29852347716792005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5143082603226801, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.592999823390191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6122983895507682, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.3493290855870654, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.36414460686698863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05665505659774661, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1549591512029933, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17026630619874156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.48142654811451424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12483174316670886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.330083876754298, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2446464115145558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6001382406611039, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.029892684382667123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6264771178911697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6962421212635821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17547347275873587, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4292326975027956, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6579596313172393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36961441103906045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4018055586487945, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.51103261705264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3455734805395432, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.205898967829311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9763210402360267, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3358843540536219, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0057003124576283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1272025396904444, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37805716787821675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06426452127838786, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06848682150464352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8253904670864814, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6001382406611039, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9597819980321618, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.203060934714169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6962421212635821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10542564947750664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.774218408039124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.092548457167358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7411164185107066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09011434667878811, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.592999823390191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.493593007218472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0351836655268922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5397369673531144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05665505659774661, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8427091626732653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43553460060153804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.31207296494843473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12483174316670886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06848682150464352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9119056725276634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6001382406611039, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2416379864540463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3591109501810497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6962421212635821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10542564947750664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.139223549146724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.092548457167358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7411164185107066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09011434667878811, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.592999823390191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.493593007218472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.2315327120468273, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5397369673531144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20177381346055134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0057003124576283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17026630619874156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.31207296494843473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12483174316670886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06848682150464352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9357186346176428, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6001382406611039, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9597819980321618, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3591109501810497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6962421212635821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10542564947750664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6853402766665981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7805938685415366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29286690427349904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09011434667878811, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.592999823390191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.493593007218472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.535592239085157, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5397369673531144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05665505659774661, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0057003124576283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17026630619874156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.31207296494843473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12483174316670886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0950556836612033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9357186346176428, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6001382406611039, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.514236533049676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6264771178911697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6962421212635821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10542564947750664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8684600339090218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6579596313172393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7240123443316223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4577333254264986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.634987717874083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.493593007218472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6332110039548384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5397369673531144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6136685533322337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0057003124576283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9545023267965245, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.48142654811451424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12483174316670886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06848682150464352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7476749040648387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36386458610238476, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.029892684382667123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6264771178911697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6962421212635821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17547347275873587, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4292326975027956, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6579596313172393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2651078741358606, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39419429566885184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.51103261705264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3455734805395432, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.205898967829311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5397369673531144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05665505659774661, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0057003124576283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10136703841027861, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37805716787821675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12483174316670886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06848682150464352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2518578917711582, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6001382406611039, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9597819980321618, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8917691469096072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7657643124298905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17547347275873587, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4292326975027956, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.092548457167358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7411164185107066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.00493657584575341, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3715599811256656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.493593007218472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.205898967829311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5397369673531144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.015161618137640595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2310007375082328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1272025396904444, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6695965904040645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12483174316670886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06848682150464352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2518578917711582, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6001382406611039, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.029892684382667123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6264771178911697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6962421212635821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17547347275873587, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4292326975027956, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6579596313172393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36961441103906045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.00493657584575341, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.51103261705264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9245771939337144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.355137217950606, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0183477200887636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05665505659774661, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0057003124576283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1007330587645663, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37805716787821675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12483174316670886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06848682150464352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.977578037556437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6001382406611039, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.029892684382667123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3551169144369326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6962421212635821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.004505316023834041, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4292326975027956, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.174351261174026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35848007893014877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.00493657584575341, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.51103261705264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.493593007218472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0351836655268922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5397369673531144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05665505659774661, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34939613185500096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17026630619874156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.31207296494843473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12483174316670886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8126775419208376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9357186346176428, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2120723218644216, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.029892684382667123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9867733990683156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6962421212635821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10542564947750664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.878016364345159, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3742084322076122, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29852347716792005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.00493657584575341, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.51103261705264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.493593007218472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.205898967829311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0438308767464384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6136685533322337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0057003124576283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1272025396904444, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37805716787821675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12483174316670886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06848682150464352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8483558380122431, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.024378360268463517, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.029892684382667123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3591109501810497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6962421212635821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10542564947750664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.139223549146724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.092548457167358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7411164185107066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09011434667878811, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.51103261705264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.493593007218472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.205898967829311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5397369673531144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4906525648681591, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2093537253913385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1272025396904444, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07748102246247121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3524424310441533, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06848682150464352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8705577964005892, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.994344950390792, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9881345212874867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06745015090971934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.909681510712427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43647722362673447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23337877914531197, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3178437692539783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6390200025991069, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9520664776953924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2786400529903005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9758816212154373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4566679581326518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8470438978325321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03792098887259343, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8161074206292523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9849578890667969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1309834161309618, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8621455571528196, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0909675764003108, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29477140941619817, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9139429577798273, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8095415444412688, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06745015090971934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.909681510712427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43647722362673447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23337877914531197, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19295200560082781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25789924782703566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9520664776953924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.03581754020821293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9758816212154373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4566679581326518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8470438978325321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03792098887259343, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0317107020389136, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5907382706347684, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1309834161309618, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5434940157861243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0909675764003108, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29477140941619817, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9139429577798273, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.754252822654432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06745015090971934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.909681510712427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35469362892523226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23337877914531197, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3178437692539783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07999132720949986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9520664776953924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.957644031033833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9758816212154373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4566679581326518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8581077603857041, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.870903845459366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8161074206292523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9648938028154936, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1826392177938665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8621455571528196, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0909675764003108, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7409579824898018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0088323453628927, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9881345212874867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06745015090971934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1864379652549928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43647722362673447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23337877914531197, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20550322806467258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4874281965674365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.5164825787494425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11204520772568258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9758816212154373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8427247474931603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8581077603857041, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03792098887259343, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8161074206292523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2501175392628302, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1309834161309618, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9556971345702343, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0909675764003108, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.028841025786549845, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0088323453628927, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.42413321481916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06745015090971934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.909681510712427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10123414542594916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1957381826086551, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.413067335891282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6390200025991069, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4327763806312337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2786400529903005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9758816212154373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11340887532744137, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.710555687129941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9342948344421337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2306548376187717, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9849578890667969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4582339834820797, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2966013683697226, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0909675764003108, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29477140941619817, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12307994833643576, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.009478654112851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06745015090971934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.909681510712427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43647722362673447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8411886232093557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3178437692539783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.385406509165425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9520664776953924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.957644031033833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9758816212154373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8427247474931603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7284444931362929, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03792098887259343, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6357044111477226, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3418612568611188, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1309834161309618, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4946850984098117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0909675764003108, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.31557537994228535, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0088323453628927, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2431089312300814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8361941174080325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.909681510712427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43647722362673447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3640458733473033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3178437692539783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.385406509165425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9520664776953924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9305911606868406, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8846789565063841, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4566679581326518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.25343239917119065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03792098887259343, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8161074206292523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9849578890667969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1309834161309618, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3372260027584737, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8260994978328451, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8014048651773523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1044345804379354, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9881345212874867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06745015090971934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.909681510712427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2282277962496629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23337877914531197, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3178437692539783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6390200025991069, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9520664776953924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2902572105313166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9758816212154373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4566679581326518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0627178955372032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03792098887259343, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8161074206292523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8430720442508483, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8780993269964348, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8621455571528196, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0909675764003108, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29477140941619817, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9139429577798273, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.754252822654432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1169619869225342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.909681510712427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35469362892523226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4858605367244577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3178437692539783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17156620360530922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9520664776953924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7879602346656891, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9758816212154373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4566679581326518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.25343239917119065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03792098887259343, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.20040612291867, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06987496264636206, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.051206368862072, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4733848410367152, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.501215021071849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0088323453628927, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.754252822654432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3118394252260248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.909681510712427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43647722362673447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23337877914531197, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3178437692539783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9357471394850626, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.064959138814575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2786400529903005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7945238819961027, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4566679581326518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8470438978325321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2346899724932566, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8161074206292523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11432117767622674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1309834161309618, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9556971345702343, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2077571240663265, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29477140941619817, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10799607221738106, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9881345212874867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06745015090971934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.909681510712427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43647722362673447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3640458733473033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3180535072139273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9714675702042999, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9520664776953924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11204520772568258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9758816212154373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4566679581326518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.25343239917119065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7803267699866397, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8161074206292523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9849578890667969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.43760119716622226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9160511116631134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0909675764003108, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.31557537994228535, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.261946044889262, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.229206448844291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06745015090971934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03541455320120601, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1760545385295225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.25807942353333835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4090637779994475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9714675702042999, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9520664776953924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11204520772568258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9758816212154373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8427247474931603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43897783482112973, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03792098887259343, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6278731188518575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9849578890667969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7597687560045499, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7352688396437834, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0909675764003108, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.31557537994228535, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.261946044889262, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3713796620683825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06745015090971934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.909681510712427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35469362892523226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38084681670551335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5662426834365019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9714675702042999, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9520664776953924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.957644031033833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9758816212154373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4566679581326518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8470438978325321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03792098887259343, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8161074206292523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9849578890667969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1309834161309618, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9556971345702343, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0909675764003108, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.49311904868899653, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.38312035737717287, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1924052809889765, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7759527171754765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0382665021691784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27511897083104525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1186655152103222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8212300203045134, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.7575917224980255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5402640492701396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3808330816348845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0611230469678579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31656247149996325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470119898328979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23083598134710276, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6543773844157106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1303419369393395, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5179542452066681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27842742692906924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13049841488279967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3953207361913182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2546734245001485, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1924052809889765, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7759527171754765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3020037946914855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.314289067201554, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05257311743301468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6027350109495635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.055993351851285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0273458755083444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9912518369705845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0611230469678579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9088826524871347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7600917966428761, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2730626711311892, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.983601237691083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3318694327946092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5179542452066681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7372452865371674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16421294360167632, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3953207361913182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4448163856778795, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1924052809889765, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7759527171754765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3020037946914855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.314289067201554, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7512722461798513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6027350109495635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.051949321321948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3325801199945566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.834392256315996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2489513042925623, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9088826524871347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470119898328979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.552512712354614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0930339037556474, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8008998051284055, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7165487350882227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7372452865371674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13049841488279967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.635281580151967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3917619941309725, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1924052809889765, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7759527171754765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0382665021691784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27511897083104525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.166363390159581, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8212300203045134, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.5024827223197414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0196981768186926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6784028452505451, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0611230469678579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31656247149996325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470119898328979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.023642149634629045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6543773844157106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1303419369393395, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5179542452066681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27842742692906924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36206782304711904, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3953207361913182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2546734245001485, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1924052809889765, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7759527171754765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8012095482618413, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3533380630526301, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.43785507182330274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11125475442137162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.7575917224980255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5938557152901236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1439881896352226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.134737813159658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40312018917985504, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.362716968514269, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04898981447848766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.065591890063495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9384693501344812, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5239890171246155, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8675776548927024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13049841488279967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3953207361913182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7773330100668268, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7478147121301462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7759527171754765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0382665021691784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20367765838048613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.045838335701108956, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8212300203045134, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.7575917224980255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5402640492701396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3808330816348845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0611230469678579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14901654863122882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.006464844736992, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3902568359488349, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.065591890063495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1303419369393395, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5179542452066681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8675776548927024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13049841488279967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5244871642424274, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2546734245001485, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1924052809889765, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7759527171754765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0247978678946508, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27511897083104525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2853350934128016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8212300203045134, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.055993351851285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3325801199945566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6709573779079776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3639480375086273, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31656247149996325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470119898328979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23083598134710276, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0930339037556474, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1303419369393395, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14803232615023676, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27842742692906924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7028129541447968, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3953207361913182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2546734245001485, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1924052809889765, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7759527171754765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8012095482618413, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.314289067201554, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2853350934128016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9522093074685636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.7575917224980255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3325801199945566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1439881896352226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0611230469678579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31656247149996325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470119898328979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.552512712354614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.058017143801052, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.2150476195374615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5179542452066681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4875261757918376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16421294360167632, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.02071117491862462, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3917619941309725, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8813147433103885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7759527171754765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8012095482618413, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20367765838048613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.43785507182330274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6027350109495635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.7339397489061, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2922758349743786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1439881896352226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9123959379687026, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31656247149996325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6629279355846015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3902568359488349, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.026091749668161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.2150476195374615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5179542452066681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8675776548927024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13049841488279967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3953207361913182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8651007752145147, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0293205311270675, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9474502329157716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.308033674140559, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5101972079237074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7512722461798513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6027350109495635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.24565136093003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2922758349743786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21678298073126073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0611230469678579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7557462586403679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470119898328979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.552512712354614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8526974348958474, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8008998051284055, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5179542452066681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7372452865371674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13049841488279967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3953207361913182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2132468692386271, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.454637731838693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5831155017779597, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3020037946914855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40631656490798984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1806253774217776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6027350109495635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.055993351851285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3325801199945566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9912518369705845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8819645887554177, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9088826524871347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470119898328979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.552512712354614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0930339037556474, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3318694327946092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5179542452066681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7372452865371674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16421294360167632, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3953207361913182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3917619941309725, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1924052809889765, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7759527171754765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3020037946914855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5101972079237074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1186655152103222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9889004963529611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.7575917224980255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2922758349743786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1574858173537173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0611230469678579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31656247149996325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470119898328979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23083598134710276, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6543773844157106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1303419369393395, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5179542452066681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27842742692906924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13049841488279967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3953207361913182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24728755940133906, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1924052809889765, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7759527171754765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8012095482618413, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20750331786557566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10599114914103058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6027350109495635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.836453625962889, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2782658146534036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16468573513796803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0611230469678579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3146100896090283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6483725674756621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.552512712354614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.065591890063495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.2150476195374615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9356027564070484, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7372452865371674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13049841488279967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3953207361913182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9013020650829962, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1924052809889765, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06878004462002474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0656556476520587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20367765838048613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.43785507182330274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6027350109495635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.7575917224980255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.678321894037313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1439881896352226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0611230469678579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31656247149996325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1316474626323103, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2007611268680587, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.732721378428477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.2150476195374615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3395216047288616, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8675776548927024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13049841488279967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8413713960102087, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6704512227124105, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.259120694591903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7759527171754765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3020037946914855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27511897083104525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2853350934128016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6027350109495635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.055993351851285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5402640492701396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9912518369705845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.482122551993103, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31656247149996325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470119898328979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.552512712354614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0811777845992303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1303419369393395, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5179542452066681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9664715838961881, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13049841488279967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3953207361913182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2546734245001485, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1924052809889765, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.357174834507346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3020037946914855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8171733773739795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1728262353948915, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6027350109495635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.836453625962889, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2922758349743786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16468573513796803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0611230469678579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7557462586403679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7792816967209937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.552512712354614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.4840078958620895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8008998051284055, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5179542452066681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7372452865371674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13049841488279967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08407770937237924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9013020650829962, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1770857415831206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7759527171754765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0382665021691784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27511897083104525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1186655152103222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0283251321078357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.7575917224980255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5402640492701396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3808330816348845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0611230469678579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31656247149996325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470119898328979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23083598134710276, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6543773844157106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.4775220424476747, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5179542452066681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27842742692906924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13049841488279967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3953207361913182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2546734245001485, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1924052809889765, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7759527171754765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8012095482618413, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9586490703095701, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7512722461798513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19623713451875024, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.7575917224980255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2922758349743786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06887263985778272, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7410746484575611, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7557462586403679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6483725674756621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.552512712354614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.065591890063495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9954007508592713, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5179542452066681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7372452865371674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27719965692341625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3953207361913182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0889245164378805, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1924052809889765, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5047012989925137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4005771148396415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27511897083104525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1186655152103222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8212300203045134, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.7575917224980255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4916448445432153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3808330816348845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.799541596484757, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05854095212791549, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470119898328979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23083598134710276, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6543773844157106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1303419369393395, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3628325121394018, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27842742692906924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13049841488279967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3953207361913182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2546734245001485, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13583542067834142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38167602080529683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.711706287705312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2197887466278943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.351032053427302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6921342742669288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10755172886280273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2922758349743786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38588398571690163, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0611230469678579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2689685900336236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4620380675736429, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6899551833272654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5215258059764336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3318694327946092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4118155197859399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5705929188386827, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19508762245664957, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43514399256829395, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.846759896415933, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13583542067834142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38167602080529683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.711706287705312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2197887466278943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.351032053427302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6921342742669288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10755172886280273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2922758349743786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38588398571690163, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0611230469678579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23706440439080198, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4620380675736429, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6899551833272654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5215258059764336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8804087063357648, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4118155197859399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13171869377506845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19508762245664957, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43514399256829395, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.846759896415933, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3706630202883391, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38167602080529683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.711706287705312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3480125830739833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.351032053427302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6921342742669288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10755172886280273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.747502737042508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38588398571690163, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6397495691917603, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36710788285074764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.685599265161768, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6899551833272654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5215258059764336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3318694327946092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4118155197859399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5705929188386827, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19508762245664957, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4799843972768523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.846759896415933, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34093051467351015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38167602080529683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.711706287705312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9757562940203038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.351032053427302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1027705601254314, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10755172886280273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2922758349743786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4242444949767257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0611230469678579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2689685900336236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4620380675736429, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6899551833272654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.163354384582338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.813849632216033, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4118155197859399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5705929188386827, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5096170573587467, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.038685323400759, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.846759896415933, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41059018976230677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5412319214866319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5633500126704098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9757562940203038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.351032053427302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45508906750797323, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3726939238816191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8553305862527765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4242444949767257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29933435509715156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2689685900336236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4620380675736429, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6076846720553264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5929547041723646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.320669040625729, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8755488070281963, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8250384861442037, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19508762245664957, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0385765005102863, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8008653283243418, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13583542067834142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38167602080529683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.711706287705312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2197887466278943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.351032053427302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6921342742669288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.030664626879699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.447408630388234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6133959618148292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0611230469678579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2689685900336236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.46101441397111, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.624209542371862, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5215258059764336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3318694327946092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4118155197859399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5705929188386827, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16746806765034253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43514399256829395, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7149209757999593, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13583542067834142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9396292332818974, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.711706287705312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3262500642481665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44494581306062386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8276019627840325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10755172886280273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2922758349743786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38588398571690163, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0826519436052537, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2689685900336236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4620380675736429, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6899551833272654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5215258059764336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.35882274109736634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4118155197859399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3627191603610934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19508762245664957, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43078678549519656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7479868021772235, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7093673164948653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5412319214866319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.711706287705312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2197887466278943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9073285825498345, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9044404153635395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3726939238816191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2922758349743786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4242444949767257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0611230469678579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2689685900336236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4620380675736429, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6076846720553264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5929547041723646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3318694327946092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4118155197859399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39122168982794414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19508762245664957, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7437868368917164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.846759896415933, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13583542067834142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5412319214866319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.711706287705312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9757562940203038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.351032053427302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6921342742669288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3726939238816191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2922758349743786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.053648723329849, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0611230469678579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.917403129967997, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4620380675736429, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6899551833272654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5929547041723646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3318694327946092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4498619807847857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5705929188386827, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4303793106899295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8493362812737342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.846759896415933, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6881626329460576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38167602080529683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.711706287705312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2197887466278943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.351032053427302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6921342742669288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5640399020758149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46203202713373503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17647909875235976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0611230469678579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2689685900336236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4620380675736429, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6899551833272654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5215258059764336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3318694327946092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.339500302588275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5705929188386827, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19508762245664957, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43514399256829395, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.846759896415933, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5755579942570372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7639153072350284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3015587954156568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0546164316596403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3802773495288231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18470590286228283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9239914828945983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46052165253112237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9765801406323171, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7501295869449514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.364265058745187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8494886932494083, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6393250062981801, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7183311291173476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0355909472608702, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5649313870732513, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2691660756046195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.32265832218593116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.6698435374885774, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4744511417244106, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.432270156238987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.37806640205887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6949930773832333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6471898951223506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3347974536539995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29112787661551837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.617135024754747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6845559118991204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6745164739771554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0530851619735755, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7732624941579163, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6382198163008879, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09340851511268355, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7183311291173476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44114228226770996, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9942159196051663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9139574357919666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5996468601864771, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.27429548457264, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18572466254500977, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5755579942570372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8532526947430616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2861594801892816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4473783228290901, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30547842091933813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2294925313390339, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9239914828945983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7998585735073676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6745164739771554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6504656153816868, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4266366199430998, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8494886932494083, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09340851511268355, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4338110260463655, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0355909472608702, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8881321306688073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4822036115872177, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3646759836632969, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.6698435374885774, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8418123955586247, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.432270156238987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7639153072350284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9159582494197285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6471898951223506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10252035061458453, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29112787661551837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.748022100461391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06337540253373272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9765801406323171, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7501295869449514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.438455833692166, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8626803382301014, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.777583853545977, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1824522199346041, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9657077521172284, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8881321306688073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4994603630365624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33736996978406303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.6698435374885774, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4744511417244106, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.432270156238987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7639153072350284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2861594801892816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0546164316596403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9680027330719327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29112787661551837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.617135024754747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8183402972356261, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6745164739771554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6840762856353564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9304267838811398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6382198163008879, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17219206172427537, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5666044372033325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44114228226770996, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.049575714208646815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19685428606817124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33736996978406303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.27429548457264, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4744511417244106, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.491886827477531, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.087573418004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2861594801892816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6471898951223506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3288845796261568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07821878991525535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.237870160042544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2078337418757076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.731451931888534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1830205402243386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.438455833692166, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9359723228557704, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09340851511268355, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.49947832673741344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44114228226770996, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8881321306688073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4994603630365624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3646759836632969, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.7332816912070754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23015511816643117, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.432270156238987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7639153072350284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6035544537181073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22649187349321032, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3802773495288231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18470590286228283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3711355874914006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46052165253112237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4694431891616613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9719532069758399, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.136823684704428, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6382198163008879, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09340851511268355, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7183311291173476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0355909472608702, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0914810545452642, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4994603630365624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5055003460681197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.6698435374885774, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4744511417244106, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5755579942570372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.273763353853752, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3015587954156568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6471898951223506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9680027330719327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18470590286228283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.617135024754747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.835081611817273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9765801406323171, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7501295869449514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.364265058745187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8494886932494083, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6393250062981801, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6874440378916731, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09272474152456134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5649313870732513, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2691660756046195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33736996978406303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.6698435374885774, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23015511816643117, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6951945818698905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7639153072350284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2731342052742013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6471898951223506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.427679396832796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29112787661551837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4523788301245184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06337540253373272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9765801406323171, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24917161861568993, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.364265058745187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8494886932494083, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6393250062981801, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46209286101232144, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9657077521172284, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7648860671678581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2899030918257794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33736996978406303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.27429548457264, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4744511417244106, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9678780967693967, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7639153072350284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6949930773832333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0546164316596403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3802773495288231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18470590286228283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.379372521214542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6845559118991204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9765801406323171, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3975180602068246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.364265058745187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6382198163008879, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7645033997458124, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46209286101232144, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44114228226770996, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.27621467415862117, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4994603630365624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22006644337077175, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.609855883585772, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23015511816643117, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1778662395712058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.34194567657296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6962421212635821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.921923117207125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3561793132304474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9401577557989538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0928051112634467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6763967629906822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.592999823390191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1561810084443183, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7808248363047621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4596533287592012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3836402656440824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9913140466703421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30826042057075576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18492985061620193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7409044703158216, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7205346717744912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.8847857255255827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4374450279626507, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3750783056530158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.912454257057414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1706660709324136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10542564947750664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7375031231933626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9203682941118783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8251106146614102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6763967629906822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.592999823390191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7106841117323182, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7808248363047621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4596533287592012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4604408933159534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9913140466703421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30826042057075576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3817074957435147, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3317758875692032, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7205346717744912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.8847857255255827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42305267452393597, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1778662395712058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.34194567657296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6962421212635821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10542564947750664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8984729031890986, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9401577557989538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.189961566998666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6763967629906822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.592999823390191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7106841117323182, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7808248363047621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4596533287592012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3836402656440824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4842829470746937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30826042057075576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.22677708086975346, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26841576190958455, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7875484078242855, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.8847857255255827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41636041343961283, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1778662395712058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.051733476659062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09282400188215723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10542564947750664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9572999400580469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.004751333049352491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5174031292398478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13293652344169393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.592999823390191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7106841117323182, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8879296299524703, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4596533287592012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3836402656440824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9913140466703421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30826042057075576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.39519530546777204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3317758875692032, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7205346717744912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.8847857255255827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41636041343961283, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1778662395712058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4177494134396278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6962421212635821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10542564947750664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9572999400580469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9401577557989538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8251106146614102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6763967629906822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.142070640367755, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7106841117323182, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7808248363047621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.952638066297589, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3836402656440824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9913140466703421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30826042057075576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.39519530546777204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09673217740933793, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7205346717744912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.8847857255255827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41636041343961283, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1778662395712058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.34194567657296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6962421212635821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10542564947750664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9572999400580469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9401577557989538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.109988361111954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6763967629906822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.592999823390191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1987088390553593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7808248363047621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4596533287592012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7807581174105268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9913140466703421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30826042057075576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17395735545281102, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3317758875692032, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7205346717744912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.8847857255255827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9451343476889202, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0624404960243554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0705327467424284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6962421212635821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10542564947750664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9572999400580469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.627357045400065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8251106146614102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6763967629906822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.592999823390191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7106841117323182, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3449679808476438, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4596533287592012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3836402656440824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7971925850092086, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30826042057075576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.059087977042252826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3317758875692032, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7205346717744912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.9229420744833665, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12885449620276435, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1778662395712058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.34194567657296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6962421212635821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08755046840090365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9572999400580469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9401577557989538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7606668084807939, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47697572852608594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6404976655405983, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9495963140822585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7808248363047621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4596533287592012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3836402656440824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9913140466703421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30826042057075576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05939136852822591, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32863931117465095, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7205346717744912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.1180150388984105, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41636041343961283, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1778662395712058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.34194567657296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6962421212635821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5443403124960231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9572999400580469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9401577557989538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8251106146614102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6763967629906822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.592999823390191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7106841117323182, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7808248363047621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4596533287592012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3836402656440824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.14778389061379, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30826042057075576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0322733488088533, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9678262843861898, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7205346717744912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5683247946793872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41636041343961283, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1778662395712058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.34194567657296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7724802982352501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10542564947750664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9572999400580469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4154818149991084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8251106146614102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6763967629906822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.108008427508963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7106841117323182, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7808248363047621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.607558076467495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3836402656440824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7599222426971606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.35070436166099694, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.39519530546777204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3317758875692032, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8431835974080654, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.8847857255255827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41636041343961283, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1778662395712058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.34194567657296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9323464316373768, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10542564947750664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9572999400580469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9401577557989538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8251106146614102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6763967629906822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.592999823390191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0310153244775124, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7808248363047621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32506294618418624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8310104200596307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9913140466703421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30826042057075576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.39519530546777204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.013623580248858513, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9084989163166249, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.8847857255255827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41636041343961283, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1778662395712058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.34194567657296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3859305992320704, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36499117575861645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9572999400580469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9401577557989538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8251106146614102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6763967629906822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6656718365214216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4131866967605958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7808248363047621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4596533287592012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3836402656440824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9913140466703421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12698718902406847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.39519530546777204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3317758875692032, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7205346717744912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0886349560678652, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41636041343961283, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2734908563056806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9717010473778769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6962421212635821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.37820877300795686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9644871380540174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9401577557989538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8251106146614102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6763967629906822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.592999823390191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7106841117323182, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7625948246962148, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4596533287592012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3836402656440824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.32543235141323323, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30826042057075576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.39519530546777204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3317758875692032, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5853537193851848, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.8847857255255827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41636041343961283, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7090098594792718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0245461626128956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3020037946914855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.314289067201554, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.209373742778125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5626340270583706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.7575917224980255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5779900721572786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9161151634818872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16380957948322356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13216198311351213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4370406746479922, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.552512712354614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8308996324102615, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3318694327946092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03601685004737831, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.219960089899967, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9690480562761228, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11680375021163258, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27460944376382307, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1541257810412586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7188016046478052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6691613308804367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27486327755458606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8671741339500116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5626340270583706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.7575917224980255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6960801811302169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9912518369705845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16380957948322356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31656247149996325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3896482022107628, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.552512712354614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2960898352235324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3318694327946092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5362991399628199, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1549072640612672, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2851044978303574, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11680375021163258, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7070157572738442, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2488485048652627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9876921231128197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3020037946914855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.314289067201554, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.209373742778125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.900493407681176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.7575917224980255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0383874989815456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4400044531276476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16380957948322356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39725575687942316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3896482022107628, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.588935509404549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8308996324102615, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3318694327946092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0417371389925512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.573908191159179, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2851044978303574, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2810780044356707, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27460944376382307, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2488485048652627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.633454751997901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3020037946914855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.314289067201554, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.209373742778125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5626340270583706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.7575917224980255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.531641574850234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9912518369705845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16380957948322356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31656247149996325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3896482022107628, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.552512712354614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8308996324102615, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3318694327946092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.734432445721662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.219960089899967, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2851044978303574, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23939670061044294, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21402402921008912, enabled: true}
species:
  - id: 41
    best_fitness: 10
    last_improved: 49
    created: 28
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014]
    representative:
      id: 9907
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9471320112781791, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0617557264493547, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6810760545065939, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.008840927929125941, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4735541851047651, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.02629708826005761, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.17515498889408398, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.6987413163002563, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.9589276450637447, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5098378168773536, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.56116034011815, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2357689841298574, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7663594112562504, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6726681623793762, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5084814493404115, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5592459295832772, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2348714459464447, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.5338280653202245, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6242231650657755, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.5468054404333638, enabled: true}
  - id: 97
    best_fitness: 9.397671625273672
    last_improved: 92
    created: 66
    members: [10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030]
    representative:
      id: 9927
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.30632916140092914, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.242362892850752, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6962421212635821, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.10542564947750664, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.7804743799729952, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.092548457167358, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.29852347716792005, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.00493657584575341, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.9579642869375655, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.6426341585825128, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.205898967829311, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5397369673531144, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.05665505659774661, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0057003124576283, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.9141915757159058, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.31207296494843473, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.12483174316670886, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.06848682150464352, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.022817488793183, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6001382406611039, enabled: true}
  - id: 120
    best_fitness: 8.337965316349973
    last_improved: 97
    created: 78
    members: [10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043]
    representative:
      id: 9940
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9059656531658997, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.06745015090971934, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.3834066565026757, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.35469362892523226, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9268714976805625, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.710197823521007, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9714675702042999, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.545595083961482, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.2786400529903005, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9758816212154373, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.31406730816020034, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.1139513572515816, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.44488277459037034, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.24316697503196283, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9849578890667969, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.1309834161309618, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.8621455571528196, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0909675764003108, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.05295443026670443, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0088323453628927, enabled: true}
  - id: 125
    best_fitness: 10
    last_improved: 98
    created: 83
    members: [10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062]
    representative:
      id: 9954
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.1924052809889765, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7759527171754765, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.0382665021691784, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.1909723724204666, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.43785507182330274, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8212300203045134, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -4.7575917224980255, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.2957040500674495, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.16468573513796803, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.0611230469678579, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.31656247149996325, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.88050124548049, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.20976853786259242, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.6543773844157106, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.1303419369393395, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5179542452066681, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7372452865371674, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.13049841488279967, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2308397127383794, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7905995273456066, enabled: true}
  - id: 141
    best_fitness: 1.6898265817498626
    last_improved: 93
    created: 93
    members: [10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072]
    representative:
      id: 9969
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.13583542067834142, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.38167602080529683, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.711706287705312, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2197887466278943, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.351032053427302, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6921342742669288, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.10755172886280273, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.2922758349743786, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.38588398571690163, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.0611230469678579, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.2689685900336236, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.4620380675736429, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6899551833272654, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.5215258059764336, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.3318694327946092, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.4118155197859399, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5705929188386827, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.19508762245664957, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.43514399256829395, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.846759896415933, enabled: true}
  - id: 147
    best_fitness: 10
    last_improved: 97
    created: 96
    members: [10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082]
    representative:
      id: 9991
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.5755579942570372, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.7639153072350284, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.3015587954156568, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0546164316596403, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3802773495288231, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.18470590286228283, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.9239914828945983, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.46052165253112237, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9765801406323171, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7501295869449514, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.172062309416881, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8494886932494083, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6393250062981801, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.46706722494998143, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.0355909472608702, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5649313870732513, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.2691660756046195, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.32265832218593116, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.1582100534800643, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4744511417244106, enabled: true}
  - id: 148
    best_fitness: 1.6898265817498626
    last_improved: 97
    created: 97
    members: [10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095]
    representative:
      id: 9997
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9339681304282813, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.34194567657296, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6962421212635821, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.23421976715604476, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4014977254823793, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.9401577557989538, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8268917287219538, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3257554507079754, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.592999823390191, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8391214855935266, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.0626878046708409, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9785958673696828, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.40659961108287945, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9913140466703421, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.40989646897501447, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.09678673304679308, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.3317758875692032, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6518417963656068, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.8847857255255827, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.41636041343961283, enabled: true}
  - id: 150
    best_fitness: 0.4494769248381348
    last_improved: 99
    created: 98
    members: [10096, 10097, 10098, 10099]
    representative:
      id: 9998
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.2488485048652627, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.0245461626128956, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.3020037946914855, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.314289067201554, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.6766566344208844, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.09459947397838708, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -5.082236039380944, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.386056921256439, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9912518369705845, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5302461912769476, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.31656247149996325, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.3896482022107628, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.552512712354614, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.38661622408547003, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.3318694327946092, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.42840237357769084, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7478533626165412, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.2851044978303574, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.12484181640136566, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.27460944376382307, enabled: true}
  - id: 151
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10015]
    representative:
      id: 10015
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9471320112781791, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.775849458780675, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9137597640026771, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.6037819823444384, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4735541851047651, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5055216263844475, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7247695105070757, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.01579278297265, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.3944077824643086, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.408119570537321, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7842653668324164, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5828503235703297, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.5722766157368404, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.06812483443158085, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.5978302134351272, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7241218986884791, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2348714459464447, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.1647316026635273, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5611563953269381, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6785285117476028, enabled: true}
champion:
  fitness: 10
  generation: 20
  genome:
    id: 2099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5372854965087691, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4293088571067845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5570545095881776, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6575751460647972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6840563627791543, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1802514499515318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.009628047035487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7348316787959165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28601174960843617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6083703473198425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1608120807397393, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.020554865597134903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1226064035559453, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6527685020129355, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.46470745120663515, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.22507286746676677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7913281288351528, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.40877172749678115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24603146821095123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7601436012728335, enabled: true}
history:
  - [0, 1.007207788823977, 0.025265215965784567, 0.13444794554665776, 0, 75, 3, 6, 20, 0]
  - [1, 1.007207788823977, 0.08083610065618167, 0.22126729972082276, 0, 100, 5, 6, 20, 0]
  - [2, 3.110734104600709, 0.17647209877788422, 0.4491201656801555, 0, 272, 3, 6, 20, 0]
  - [3, 3.7531109885136473, 0.29437199219845217, 0.695455459345943, 0, 353, 5, 6, 20, 0]
  - [4, 3.7531109885136473, 0.409001066114421, 0.6992475080272159, 0, 400, 4, 6, 20, 0]
  - [5, 3.7531109885136473, 0.3363685869311409, 0.6684958778682017, 0, 553, 3, 6, 20, 0]
  - [6, 3.7531109885136473, 0.4461304160570265, 0.7688841679864646, 0, 648, 4, 6, 20, 0]
  - [7, 3.763922759339339, 0.23915091433745658, 0.6420582303885424, 0, 757, 4, 6, 20, 0]
  - [8, 3.763922759339339, 0.4107573887515834, 0.7649719695476299, 0, 857, 4, 6, 20, 0]
  - [9, 3.763922759339339, 0.5285014789955698, 0.791312331383731, 0, 900, 4, 6, 20, 0]
  - [10, 3.763922759339339, 0.47857088779184065, 0.8145520612691208, 0, 1000, 3, 6, 20.01, 0.01]
  - [11, 3.763922759339339, 0.42170215410999573, 0.7967258743727064, 0, 1100, 7, 6, 20, 0]
  - [12, 3.763922759339339, 0.5056732038298697, 0.789484190854019, 0, 1200, 8, 6, 20, 0]
  - [13, 3.763922759339339, 0.5707295979240221, 0.7766250774754616, 0, 1350, 6, 6, 20, 0]
  - [14, 3.851815783431244, 0.4914907549727164, 0.8428505058839187, 0, 1433, 6, 6, 20, 0]
  - [15, 3.851815783431244, 0.42539335180876736, 0.7896031919358784, 0, 1549, 7, 6, 20, 0]
  - [16, 3.851815783431244, 0.587037798465927, 0.8415561988780346, 0, 1600, 8, 6, 20, 0]
  - [17, 3.851815783431244, 0.49706769372788406, 0.8095007491365402, 0, 1700, 7, 6, 20, 0]
  - [18, 4.269560574765341, 0.6781588200945664, 0.9601409880273926, 0, 1810, 7, 6, 20, 0]
  - [19, 4.269560574765341, 0.7224585593190496, 0.8858770495109034, 0, 1900, 6, 6, 20, 0]
  - [20, 10, 0.621454751321235, 1.280850172610462, 0, 2099, 8, 6, 20, 0]
  - [21, 10, 0.5947506799770615, 1.2662711158956463, 0, 2173, 7, 6, 20, 0]
  - [22, 10, 0.576746881163046, 1.238726298443242, 0, 2269, 6, 6, 20, 0]
  - [23, 10, 0.5735389668980738, 1.5311417845231976, 0, 2365, 8, 6, 20, 0]
  - [24, 10, 0.668651290214576, 1.3910957951280511, 0, 2459, 9, 6, 20, 0]
  - [25, 10, 0.5383772789096946, 1.390705797205717, 0, 2538, 7, 6, 20, 0]
  - [26, 10, 0.7510887603047778, 1.5487747927176676, 0, 2654, 7, 6, 20, 0]
  - [27, 10, 0.7684745699085984, 1.5914017237801903, 0, 2754, 10, 6, 20, 0]
  - [28, 10, 0.7986307590629044, 1.576922746055813, 0, 2847, 12, 6, 20, 0]
  - [29, 10, 0.8329096827903824, 1.6934866391538712, 0, 2924, 7, 6, 20, 0]
  - [30, 10, 0.7882780575716386, 1.6587229143666404, 0, 3042, 9, 6, 20, 0]
  - [31, 10, 0.8149033753392092, 1.7775964853927533, 0, 3109, 9, 6, 20, 0]
  - [32, 10, 0.6587530681737614, 1.5565332503645481, 0, 3233, 6, 6, 20, 0]
  - [33, 10, 0.7548981578828013, 1.6701984606946527, 0, 3311, 6, 6, 20, 0]
  - [34, 10, 0.7655377986212859, 1.661498830394185, 0, 3419, 7, 6, 20, 0]
  - [35, 10, 0.9213218601715468, 1.6651899999827022, 0, 3515, 8, 6, 20, 0]
  - [36, 10, 0.8139898601148506, 1.7885843216334112, 0, 3616, 11, 6, 20, 0]
  - [37, 10, 0.9148517189166716, 1.7895640345487385, 0, 3715, 11, 6, 20, 0]
  - [38, 10, 1.028169906400071, 1.8965514151164762, 0, 3808, 10, 6, 20, 0]
  - [39, 10, 1.0174690955583494, 1.9935729930336268, 0, 3914, 9, 6, 20, 0]
  - [40, 10, 0.7928362453878935, 1.8064666414837183, 0, 4011, 9, 6, 20, 0]
  - [41, 10, 0.9395865518620995, 1.788763242673865, 0, 4122, 9, 6, 20, 0]
  - [42, 10, 0.9299762520467493, 1.840793461801338, 0, 4214, 8, 6, 20, 0]
  - [43, 10, 0.8608990453381079, 1.796944922945224, 0, 4325, 8, 6, 20, 0]
  - [44, 10, 1.0244477175382571, 1.7910444090529083, 0, 4409, 9, 6, 20, 0]
  - [45, 10, 1.0843312736608675, 1.9139824916944714, 0, 4515, 10, 6, 20, 0]
  - [46, 8.843220922047623, 0.6364957329185124, 1.56382712575969, 0, 4600, 11, 6, 20, 0]
  - [47, 8.843220922047623, 0.961445858892768, 1.4775419204665339, 0, 4700, 9, 6, 20, 0]
  - [48, 8.843220922047623, 0.8601120900743231, 1.519209392123943, 0, 4800, 7, 6, 20, 0]
  - [49, 10, 0.9724404605872388, 1.692458513246594, 0, 4922, 6, 6, 20, 0]
  - [50, 10, 1.0450885857717975, 1.9163867084316228, 0, 5000, 5, 6, 20, 0]
  - [51, 10, 0.8879103234550905, 1.6599507104954923, 0, 5100, 6, 6, 20, 0]
  - [52, 10, 1.0379312441979875, 1.295359044002299, 0, 5200, 6, 6, 20, 0]
  - [53, 10, 0.9384234339407652, 1.2742251240427103, 0, 5300, 6, 6, 20, 0]
  - [54, 10, 0.8173273858363967, 1.235753909373428, 0, 5400, 9, 6, 20, 0]
  - [55, 10, 0.948372555793662, 1.2317952723520356, 0, 5500, 7, 6, 20, 0]
  - [56, 10, 0.9649973208938133, 1.255549413662926, 0, 5600, 8, 6, 20, 0]
  - [57, 10, 0.8836906820749141, 1.2401665482900002, 0, 5700, 6, 6, 20, 0]
  - [58, 10, 0.9290932781142436, 1.211942771874049, 0, 5800, 8, 6, 20, 0]
  - [59, 10, 0.8455850142159756, 1.4941374132381366, 0, 5900, 6, 6, 20, 0]
  - [60, 10, 0.8221358124659548, 1.4022066612087922, 0, 6000, 6, 6, 20, 0]
  - [61, 10, 0.992065204651863, 1.2395428594427684, 0, 6160, 6, 6, 20, 0]
  - [62, 10, 0.9772632640156074, 1.4965501274686737, 0, 6252, 6, 6, 20, 0]
  - [63, 10, 0.9775973279206931, 1.8086439763733315, 0, 6300, 8, 6, 20, 0]
  - [64, 10, 1.149697571863212, 2.225396290748996, 0, 6425, 9, 6, 20, 0]
  - [65, 10, 1.0194716996777387, 2.1450803613165546, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 0.8430401539421517, 1.8176300002343873, 0, 6600, 6, 6, 20.01, 0.01]
  - [67, 10, 0.8177003299844688, 1.8843666312402276, 0, 6700, 9, 6, 20, 0]
  - [68, 10, 0.7112110791224652, 1.758610918002855, 0, 6800, 10, 6, 20.01, 0.01]
  - [69, 10, 0.8015050488638064, 1.4678690778468177, 0, 6900, 9, 6, 20, 0]
  - [70, 10, 0.9495755935029296, 1.6013176714233623, 0, 7000, 8, 6, 20, 0]
  - [71, 10, 0.7838243990800673, 1.5598347788274496, 0, 7100, 10, 6, 20, 0]
  - [72, 10, 0.7867709131485096, 1.523735014947899, 0, 7200, 12, 6, 20, 0]
  - [73, 10, 0.8303799090181383, 1.7323158965410486, 0, 7300, 12, 6, 20, 0]
  - [74, 10, 0.882606292514619, 1.7608793166644507, 0, 7400, 13, 6, 20, 0]
  - [75, 10, 1.150155908195619, 2.0667506390707633, 0, 7500, 11, 6, 20, 0]
  - [76, 10, 1.2205298991926816, 2.18609773257019, 0, 7600, 9, 6, 20, 0]
  - [77, 10, 1.0356117292136071, 1.959845443515247, 0, 7700, 8, 6, 20, 0]
  - [78, 10, 0.9145180676452334, 1.9885655760436924, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 0.7341606427351838, 1.771826674417743, 0, 7900, 10, 6, 20, 0]
  - [80, 10, 0.7886421599134843, 1.568831167658595, 0, 8000, 7, 6, 20, 0]
  - [81, 10, 0.9233566011920199, 1.711485545344456, 0, 8100, 9, 6, 20, 0]
  - [82, 10, 1.0296195776260124, 1.679421275398054, 0, 8200, 9, 6, 20, 0]
  - [83, 10, 1.0255725551115233, 1.8668012575590442, 0, 8300, 11, 6, 20.01, 0.01]
  - [84, 10, 1.0992241635038724, 1.966004931440603, 0, 8400, 8, 6, 20, 0]
  - [85, 10, 1.0137112003318938, 2.094646060278617, 0, 8500, 9, 6, 20, 0]
  - [86, 10, 0.9272361657360648, 1.9489483533993772, 0, 8600, 8, 6, 20, 0]
  - [87, 10, 0.9666507933962546, 1.9660527745038128, 0, 8700, 9, 6, 20, 0]
  - [88, 10, 1.0779177393566377, 1.8766955546182917, 0, 8800, 10, 6, 20, 0]
  - [89, 10, 1.0160734323702265, 1.7740447193803466, 0, 8900, 10, 6, 20, 0]
  - [90, 10, 1.016119418676247, 1.8225740854977268, 0, 9000, 8, 6, 20, 0]
  - [91, 10, 1.2405077316308013, 1.99177383325085, 0, 9100, 10, 6, 20, 0]
  - [92, 10, 0.848884300937946, 1.9189074010438767, 0, 9200, 7, 6, 20, 0]
  - [93, 10, 1.1014585882772758, 1.9366011526392979, 0, 9300, 8, 6, 20, 0]
  - [94, 10, 1.0284803976200416, 1.7852276872384183, 0, 9400, 10, 6, 20, 0]
  - [95, 10, 1.0222978881731049, 2.041496919261545, 0, 9500, 12, 6, 20, 0]
  - [96, 10, 1.1964681376425905, 2.10006265685392, 0, 9600, 8, 6, 20, 0]
  - [97, 10, 1.2316950941035318, 2.469600782755709, 0, 9700, 8, 6, 20, 0]
  - [98, 10, 1.1251204199062124, 2.288425519057823, 0, 9800, 9, 6, 20, 0]
  - [99, 10, 0.9278668750898794, 2.135508458693564, 0, 9900, 8, 6, 20, 0]
# checksum 892f0e2631c2e623
