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

rng: 10354474311209228105 702205852021398817 6153085002086430708 8806581547382784121 7662668655693604026 11799859899504339877 12465582315940840122 14822252707292095397 7454724628451493834 8279195793161648025 6171351671594062440 16078002402038927348 16629992230672399920 3195967580069732753 5601880840861396192 4404019114530907886 13398644646533660619 9545883295348312026 13508158862770054523 2455240884238165948 15541633711665323091 12064959154299695362 17336032432580976023 7045369960968303992 14451961316882257031 6976893186066532036 10565372411428634601 8528414726983644403 17075737807540262728 11025289623511195709 12171813124911342881 14811190577481283277 16049981019217496183 5332250981737927665 11795584602065640084 8147989239749607081 1481319039511978634 17879769242476080225 2510738301452480610 6237427446138063726 12890737168028162991 14774136325481417782 6005736615813079463 3587383958940643944 5088944203067752906 4118727611701989833 2474545201797791919 9354788535334217241 1768792094977604449 9037753547065214477 16859953100993852657 359134254347680544 10079598627371474487 4860723008349443062 10842454338157112299 2190683900684360048 3594177746996321965 16338557703403532468 13753658717139892065 14653311720789851469 14632833458798369669 14600944932696078763 15426136243617986689 2589358730596410378 14432845807990884833 815767353886817677 16203003097528103706 11778659466492018563 3963493861401325626 17546602114056583307 10964191699215825943 17018591316686109275 6355912334660430443 14338143201085937174 10713104183889661424 13408220245952876808 1426004659367749636 4532973777331201355 3744850503055065487 17293836174185878174 17409817146922657385 5409578947042560791 15978060983261957902 1830619126141904861 3511171653784530455 6108880027680037089 5741625990299765085 15824058235713919717 13944831938348877818 12047752095237355132 8550124911891993000 7920015458510314515 4741850210945780783 12164468855144979687 12163044622859757210 8254853510448348576 15478676435143088318 12958979493845828357 5183882762378583414 3277768004976645308 10363642017075794890 3840619666762997958 18168083508864078261 6061094415464587145 10924264715912459735 2475965450520246230 769344519120832333 1517320927963962767 2345578342836951433 11729301223629874648 13774097386962683936 216269148316275013 1657491379415913220 8287257602716036990 4528563301477699535 16789431199704063238 14549777916595702160 4680147953130627926 9500812163496542981 4669285190694758834 5846389555983892123 6467369659756330283 1133001864949417980 14772416392289894243 11797009685994525858 4303031874365342894 8266878368805062872 2684924697512455518 5198829189215651026 4830225903989183777 11202738631114973362 3006662205904449337 2969978288002664143 16449669182869832255 2042175458451893597 6807271531530259489 3354182291824730010 11422230984091190464 5531116149232671922 18004525439798152022 8549689929688513137 13308088272184248901 4943776089120914263 5128876728338350935 1745729490469010377 5639413692534501210 13317353691427936361 12704519771452291811 1404736759032236144 17276904965336047445 15296572830062127426 14562257379659310344 8441016495905134494 14826790123743727394 5080679845479733741 3119082947908122717 5125948381866980777 4182482272150674050 442407266917515689 11667460363929833827 6386511941526991940 9226423972785874016 4213958764942055751 14655393750947102143 12679144454846323828 8415413498858109198 8140935597476479863 9166337180006502517 5769241674032316524 3028289156705286672 10327780420932966912 3738490709046489023 15698010885397942569 2485556508271231977 1386470228678937899 15285987402613737662 10571669952611512289 13470261392419948186 6452188076991246013 10391457092939507915 1452583284004430734 1312386280595550847 4287423718350053952 5432389287725526678 4440228613555544965 12284511890576158458 13672873705246576151 15526517690020986060 4851969663728056727 17625072325502921258 13969999062681562347 16232370312566117516 9355779067685064691 13310089566367989302 9890242040313740153 15128407391754980928 7213107089271616606 15851587683615223144 6197365480182883773 1455811289457813135 14929794771362134628 9356303596110854132 8711178707542451140 14681505469857685278 9036879362716774026 6866918698545335652 16767656879658382150 16857905546049028065 14734362689806606126 17057036938604721832 10444901152874591131 6725082833258735748 5926126840710528750 5032603253625927724 15991222778747579203 10894199631559049925 742482269108256188 7971938179230898539 14699877497131367125 14732203284274427305 17035812188244907481 3821192304307393604 4652035870390887097 2529277370850225415 15324814953266451271 17957491446359756046 11320566251777357316 18294894413826175417 7420774800513980469 11022672364321446130 10599501282107388489 5073587266169165295 13963352910045647210 770487795671843696 15530807468777812933 5570571905535500910 7737289172597445776 11773062161360646299 3444274367111263973 16816152102815150878 848202165730514540 9925999494758435925 1159137347421811155 15038676067237768844 16974593422537451347 1982189840768141440 12461102396779720983 4960740994342617077 7286310157864281646 16915904209282158781 3634858459024641552 11959213546257741617 16293008660186985580 2489096645722806997 10626697951765028647 12685122127893967561 8840914631119761953 17407999159550518744 14473785690275894 18073111051158306665 6746307475068145543 13802589549039303557 13665665788348265017 12222824572290096971 5513147442537390307 4242433256632662113 81764570131951521 1732107726289006893 17405379375463476457 12476273940319750986 13224632866329875940 12090836019742348751 2030045766711395833 6912356443578430908 4026211555086692259 18360508041914246797 11443851960354980190 10378176706340591783 7326675102711109858 7543591013885844252 17746786442265395890 7447482511483366017 13577333901587450198 12852826269415371675 3131895159293838871 18305057506010074615 9464068971014823293 12151717290420181000 8534488732742484929 11982242470982609454 11031072777305696846 4736694582867750317 3857640174287089375 16109919628141919973 6539510454098862625 2302039420362118914 6195478082179564398 1346031102441120079 1097041222466989431 3524183947628032079 3955627298284657409 11102377812867902396 15540061758562312492 3000550625288291299 10638656166536500407 17001158788829527164 11538436049331447933 18298027269249754552 11332459632028630286 14957735804779528393 2847036316907739074 15034572326109243920 289
next_genome_id: 10100
next_species_id: 47
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 11, 18], [2, 5, 2], [2, 6, 7], [2, 7, 10], [3, 5, 3], [3, 6, 8], [3, 10, 16], [4, 5, 4], [4, 6, 9], [7, 5, 11], [8, 5, 13], [9, 6, 15], [10, 6, 17], [11, 6, 19]]
  splits: [[0, 5, 8], [0, 6, 9], [1, 6, 11], [2, 5, 7], [3, 6, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.6930835253295236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5223840436205466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2930781272937244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18418437386561942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44013220498507644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5790771571343712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.591833311945985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4007119118106957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14101162526774821, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.214652456190598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5223840436205466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29841105855305194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13671399918530378, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4622212242513608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3551786507581965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.298863755683646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5792996491307982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1381804624610773, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6187896575799419, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.6930835253295236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2005117526936484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6320804706575733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13252016882613837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8547613388215256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5790771571343712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.591833311945985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4007119118106957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.609209031785196, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.349001955185252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6844099813580508, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2930781272937244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.552435115710795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.353150737681481, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7048867461995605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.591833311945985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.605369194024613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17277759438576937, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.165302800361961, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3399469405059192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05968861660858589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5029364042000296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4622212242513608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3551786507581965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.766163412657638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.739093047986789, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48098215738757244, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.99071194672264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42486956869864534, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8300246058441756, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23499495485410016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31281717492922984, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6740930940786325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.298863755683646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.868713653763662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2209203925391789, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.650381679221952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5599451418344913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49101352024245365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18418437386561942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32196985915664744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2762259486406773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4585789849683213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5136966057092138, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14101162526774821, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.165302800361961, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0941115380602107, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2930781272937244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18418437386561942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1695894825108908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5790771571343712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.591833311945985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4007119118106957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17277759438576937, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1507907615945596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.99071194672264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5599451418344913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09439295748804241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7943932563470728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32196985915664744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6466335536685147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.3146729044222805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5136966057092138, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8591632605814219, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.531027048286747, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4063222002680959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1590504612119898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3154191540130156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.005880407461867243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3745411982426386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.298863755683646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9950128529431916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5015188472999736, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4280644356389194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9577112177107407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4994714008030605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12468603526860422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.020131910758947366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5842602410716505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.132840670048097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.383846554967424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.775832853622898, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9935845029454111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.9977328858990155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4063222002680959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2605439220539904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4284299896213014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8547613388215256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005756703131158281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.766163412657638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9422363351460996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2209203925391789, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.650381679221952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2900435215652544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49101352024245365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18418437386561942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14786085921674563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5790771571343712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.279084337003584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4007119118106957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14101162526774821, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3591385678127197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.9977328858990155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7255264010629247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1416998351538588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18418437386561942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.005880407461867243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6740930940786325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.134564633186191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8888820276834912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2209203925391789, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.99071194672264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3399469405059192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05968861660858589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12468603526860422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.020131910758947366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.967811159685557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.766163412657638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.344082284480266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.775832853622898, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9935845029454111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.676110009415795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9577112177107407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.675938592013476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7411740859307778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32196985915664744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6466335536685147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8543055184229598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.46243824313532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2209203925391789, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4280644356389194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.551975289165396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47979498844762625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12468603526860422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.768582814595552, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3491894455837691, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.186863072859072, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7009241134680988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7799589959927715, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8031485449594131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.989235526304669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14624773028582164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1416998351538588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9047168093577382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.869711581230757, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6740930940786325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.329726466199441, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5246368188962831, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1763541097545709, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28843017392866793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4280644356389194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48112836927702135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18328125728443267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13671399918530378, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.020131910758947366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09971202751265001, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.705913739432074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9229925781291761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4819672274977269, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37743217422723485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.6930835253295236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01711238838813567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2930781272937244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18418437386561942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44013220498507644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5790771571343712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6306600317475186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4007119118106957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11677843462025608, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.6930835253295236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5611492150679546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7276712391279946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.020715735918442474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44013220498507644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5790771571343712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.591833311945985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4007119118106957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14101162526774821, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.99071194672264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42486956869864534, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4994714008030605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.804614400676289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6061528685531632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1196982040015748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.484181009275169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6680464026160664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.23044927810445, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9935845029454111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.676110009415795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1008788185008336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16819006201691963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26383231682926495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32196985915664744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5710648969329639, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.591833311945985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5136966057092138, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38049006890415715, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.676110009415795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9577112177107407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4403340862167695, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6636972210543837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44013220498507644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0635453782076159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8058008776293444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4007119118106957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24047454436040586, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.531027048286747, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3399469405059192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3006738660366766, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21461302003957158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4293975540930239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3551786507581965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.284564106454781, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9229925781291761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9105733347134548, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6376552889530456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.99071194672264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36416499652051365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16819006201691963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7943932563470728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3267800572524324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6466335536685147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.3146729044222805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5136966057092138, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.362904818585914, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.99071194672264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3399469405059192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.268283925396472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13671399918530378, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4622212242513608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3551786507581965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2648524369162875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9229925781291761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.061964199188260016, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.531027048286747, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13654146391697003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05968861660858589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24148066172089258, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4293975540930239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4381234350583549, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8930716287743832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.175322624070807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7484564160706342, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0789155966051696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.408652090438722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4063222002680959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4994714008030605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18418437386561942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.005880407461867243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6740930940786325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.673005552679519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.085707592090024, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17884200922369858, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.054687320213779, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9567704119279925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43401101783248336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42057663681195007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10606479960895815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5790771571343712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8731268455017935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7214698877195564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14101162526774821, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.650381679221952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2900435215652544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11563913932225806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9378297213534381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.353150737681481, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7048867461995605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.732073347040282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.739093047986789, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17277759438576937, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1507907615945596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.99071194672264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5490686419701778, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16819006201691963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7943932563470728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4622212242513608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3551786507581965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.198196987614564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3208917413689085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4819672274977269, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4065174336705466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.615478701828662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4063222002680959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3957581380473996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13671399918530378, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.005880407461867243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5497910574280935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.279813592301374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4007119118106957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.046276326840808846, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8658096062553636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.357507364790882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36586989030720274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05968861660858589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.150206400054609, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31281717492922984, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6740930940786325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8731268455017935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.085707592090024, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.893834376366423, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3431604757110998, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.342638623560793, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2005117526936484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.029835777229932053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23499495485410016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8547613388215256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3134868227054396, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.519723551694162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6133664260492901, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.609209031785196, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.6930835253295236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5223840436205466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6791485334074464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18418437386561942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.020131910758947366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7877302289984335, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9475945183497294, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5403647853551099, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14101162526774821, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.266656617126086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.6930835253295236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.732937772564472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6347383004709237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5237577295642917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8856265753325503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3491894455837691, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.519723551694162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6133664260492901, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22606781585954977, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4798349007864837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.329663701083004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2005117526936484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9603723394269692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4284299896213014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4320826559198845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5289612654709581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.766163412657638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5955968836113366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8591632605814219, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0571126689053076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.99071194672264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5198131941529572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4994714008030605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23499495485410016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31281717492922984, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3237404197757199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.491028179985086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2908882201170204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5872183846792944, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.222217756626248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5599451418344913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16819006201691963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7943932563470728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44013220498507644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5790771571343712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.3146729044222805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5136966057092138, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8591632605814219, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9935845029454111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.257809764990982, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4063222002680959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8222863582410649, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9702254315886654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8547613388215256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5289612654709581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.298863755683646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4007119118106957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8764739568872115, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.428207196166258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6895024796479974, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5548516453908647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05968861660858589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13671399918530378, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1990192556049938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6740930940786325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.491028179985086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8293668462324715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29685556506286587, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.99071194672264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1654325674211724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23681688608108126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23499495485410016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4622212242513608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6740930940786325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.788668838607051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.390257589915414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8079615705713699, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.543418084905719, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1576464707597571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4994714008030605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13671399918530378, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2253486819047204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3551786507581965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.766163412657638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4864021914330093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4819672274977269, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.95217692145633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1576464707597571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6647848241969327, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5140345955359407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2793326863298542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3551786507581965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.766163412657638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9229925781291761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5456581508678864, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.3542939854519895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5490686419701778, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06540281604384134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13671399918530378, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4622212242513608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3551786507581965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.766163412657638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9229925781291761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4819672274977269, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.99071194672264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4298675836561421, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4994714008030605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7943932563470728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32196985915664744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6466335536685147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2909038678187965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5136966057092138, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9183321138299925, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6187896575799419, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.3542939854519895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0459914078511123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6347383004709237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12554374536996754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5256071328892464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3491894455837691, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.660703843269034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9229925781291761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8722970955146664, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.6930835253295236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5223840436205466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2605439220539904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4284299896213014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44013220498507644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5790771571343712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.766163412657638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9172531200452858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8764739568872115, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.873493737617498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5490686419701778, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3567167334992408, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.552435115710795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.353150737681481, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3551786507581965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.591833311945985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.007885301835969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4819672274977269, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.99071194672264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5223840436205466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16819006201691963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3192098745209475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.353150737681481, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7327303773206676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.3146729044222805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0925779450852795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17277759438576937, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3076830562300146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.99071194672264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4134494969180327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9294039057527466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.804614400676289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31281717492922984, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6740930940786325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0373533612787753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24762365605623615, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7484564160706342, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49332461944535677, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.551975289165396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.268283925396472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13671399918530378, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.020131910758947366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3541103114723755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4919978749926257, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9229925781291761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14101162526774821, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.95217692145633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1576464707597571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4994714008030605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23499495485410016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2253486819047204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6740930940786325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4000944930877006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.085707592090024, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5456581508678864, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7536563602583813, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.9977328858990155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4063222002680959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4994714008030605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18418437386561942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.020131910758947366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6740930940786325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.132840670048097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7009241134680988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2209203925391789, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8771042763499604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4280644356389194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2900435215652544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49101352024245365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12468603526860422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.020131910758947366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3541103114723755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.260167377742236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7009241134680988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.775832853622898, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2390882945088282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.5218804992735695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4075134264129296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32606399466339664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4284299896213014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8547613388215256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5289612654709581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.411636447504258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5955968836113366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7484564160706342, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9935845029454111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.676110009415795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9577112177107407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2605439220539904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26383231682926495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8547613388215256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5289612654709581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0005443083497012058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.903977396926844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14101162526774821, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5244202082463219, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1576464707597571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4994714008030605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2581155187900909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2253486819047204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2557745927228439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.788668838607051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.085707592090024, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5456581508678864, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1184600969986499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.6930835253295236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2005117526936484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8048670389986501, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9944547577913292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8547613388215256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5790771571343712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.519723551694162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6133664260492901, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18004847185741824, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.6930835253295236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5460725254463697, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2930781272937244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18418437386561942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0828496705176518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12259915269715094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.469162858385108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4007119118106957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14101162526774821, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8151926043225552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.308436123737027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9577112177107407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.787708093431188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13671399918530378, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4622212242513608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0635453782076159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.298863755683646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.498168120900029, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29685556506286587, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.70333744580034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.99071194672264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3399469405059192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05968861660858589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13671399918530378, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8547613388215256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3491894455837691, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.766163412657638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9229925781291761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.609209031785196, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3315567096448819, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.107264281059343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6583432613676241, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2930781272937244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05767077212074839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4293975540930239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.010791906152684994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.685961952074825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.860049477993172, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7484564160706342, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.342638623560793, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2005117526936484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2605439220539904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4284299896213014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44013220498507644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5790771571343712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.061794252940386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5955968836113366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8764739568872115, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9149655193906641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.676110009415795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2900435215652544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.787708093431188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.097579674382634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.005880407461867243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0635453782076159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.517672343304765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.498168120900029, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14101162526774821, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.165302800361961, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8597780029023737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2930781272937244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.020715735918442474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08160386516848839, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3009424864099748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.591833311945985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4007119118106957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17277759438576937, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6666561514895586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.650381679221952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2900435215652544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49101352024245365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3574877762880972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21070025756007382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0834992350352126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4446535433158998, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4007119118106957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14101162526774821, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9486699724431396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.9977328858990155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25869199792234465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49101352024245365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5374355136627953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.005880407461867243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5790771571343712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.298863755683646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4007119118106957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2209203925391789, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.531027048286747, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14624773028582164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6912280585905684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3574877762880972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.869711581230757, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.010791906152684994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8750552552016697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5246368188962831, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7484564160706342, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.531027048286747, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4075134264129296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4994714008030605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06607891063013477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4293975540930239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.010791906152684994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8731268455017935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6793730257961212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5456581508678864, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5157000601676502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5223840436205466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2930781272937244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.552435115710795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.353150737681481, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3541103114723755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.591833311945985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7009241134680988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.775832853622898, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.99071194672264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3399469405059192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05968861660858589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13671399918530378, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4293975540930239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.010791906152684994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8731268455017935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9229925781291761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29685556506286587, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.6930835253295236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1148208518281155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2930781272937244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18418437386561942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44013220498507644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5790771571343712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.591833311945985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4007119118106957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14101162526774821, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.99071194672264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3399469405059192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8311134548935437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27695002296597254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.005880407461867243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3551786507581965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.591833311945985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.903977396926844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14101162526774821, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.99071194672264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.077478357999074, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0888364363003756, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13671399918530378, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.173222928487702, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3551786507581965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6742732368352256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9229925781291761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14101162526774821, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.6930835253295236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5611492150679546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4994714008030605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03685889406857007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2253486819047204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6740930940786325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.196515219898037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4007119118106957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5456581508678864, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.3542939854519895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5490686419701778, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05968861660858589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13671399918530378, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4622212242513608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3551786507581965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.766163412657638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9229925781291761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4819672274977269, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.99071194672264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3399469405059192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7508494675443629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5564030495428736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4622212242513608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3551786507581965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2648524369162875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9229925781291761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8572748923956945, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8921994972710596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4280644356389194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0684461662499953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8311134548935437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26383231682926495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.020131910758947366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3541103114723755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.132840670048097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4865954364129887, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14101162526774821, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2390882945088282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.5218804992735695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4063222002680959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1416998351538588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8273694820030745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5573949832435334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8798547731120668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.298863755683646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9881874752218622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8764739568872115, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9935845029454111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.9977328858990155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4063222002680959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1416998351538588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18418437386561942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20582224125176263, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.724864787652922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.298863755683646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5232930809822687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8201203368088257, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2633859634371114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.676110009415795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9577112177107407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09623573439199234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12468603526860422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33585102644247433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5155244957979576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.132840670048097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7951444291973986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.775832853622898, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.99071194672264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42486956869864534, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4994714008030605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23499495485410016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7014595846598412, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6740930940786325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.877140256264854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.410120940898116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7484564160706342, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.342638623560793, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7711142333424923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.268283925396472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23499495485410016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44013220498507644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5790771571343712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8312780049478037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9229925781291761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24047454436040586, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9935845029454111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.99071194672264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4063222002680959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1416998351538588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03017203259285209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.005880407461867243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6740930940786325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.298863755683646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24762365605623615, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.031865645282432825, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4620438634340529, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.99071194672264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4063222002680959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16819006201691963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7943932563470728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4926355595153926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6740930940786325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8922771053989402, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5136966057092138, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2209203925391789, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7714931880844786, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5490686419701778, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05968861660858589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2509871802560955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4622212242513608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3551786507581965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05067273873713085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6678295262392169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4819672274977269, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.99071194672264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8408784196913275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16819006201691963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7943932563470728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32196985915664744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6466335536685147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.3146729044222805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.021264998085007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.704839610892683, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3076830562300146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.99071194672264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45269902743386203, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05968861660858589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13671399918530378, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7121479656137998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09950779462567008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.026421573264852, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9229925781291761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29685556506286587, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9861680120779936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.676110009415795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.028964853427852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.787708093431188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4839610627865493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2580587023174372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0635453782076159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.298863755683646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.903977396926844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2209203925391789, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.405916112257425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.13070960799054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5599451418344913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.236695117939453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7943932563470728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09541644890664124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1905146753180813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.298863755683646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5136966057092138, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2209203925391789, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.676110009415795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6177552535801554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.787708093431188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3234357967719506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44013220498507644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5361894662538434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.591833311945985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4007119118106957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14101162526774821, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.650381679221952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3847671287491607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6347383004709237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13252016882613837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8547613388215256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3491894455837691, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.519723551694162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6070692131079507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3489573424785637, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.342638623560793, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5223840436205466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.029835777229932053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38324223470686775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1730817981769888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3551786507581965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.771935306806756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9229925781291761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4819672274977269, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9935845029454111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.676110009415795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9577112177107407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.787708093431188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.097579674382634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4279755673770944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10218570707360164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.298863755683646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.498168120900029, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5419580783043862, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.14140525924978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5070279026237023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24149019569401897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2768688476510393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8524685928778127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6786066369715773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.3146729044222805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2098594895526396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4819672274977269, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.39835891964412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.531027048286747, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5918587558481498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4994714008030605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23499495485410016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4293975540930239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6740930940786325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8731268455017935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.085707592090024, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4670104474996197, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5140687904262968, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.00329448661812, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5611492150679546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7276712391279946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.020715735918442474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44013220498507644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0635453782076159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.591833311945985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8721996348575596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2209203925391789, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.6930835253295236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5611492150679546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7276712391279946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26481074780198754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20601344465986593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20822926706321254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.017097282702550176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2409938452439966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8591632605814219, enabled: true}
species:
  - id: 29
    best_fitness: 10
    last_improved: 72
    created: 67
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9966
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9878157774236407, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.220431992231969, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5442872534597184, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0463588444890777, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.4156035604978595, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8547613388215256, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.24351788414340886, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.72850082128323, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7790947941412344, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2829172053989176, enabled: true}
  - id: 46
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10010, 10058]
    representative:
      id: 10010
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.39396688765105525, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4280644356389194, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.9577112177107407, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4994714008030605, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.12468603526860422, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.020131910758947366, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5842602410716505, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -4.132840670048097, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.383846554967424, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.775832853622898, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 383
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
      - {innovation: 0, source: 0, target: 5, weight: -1.7742960011666438, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5019890758877825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3445747707610438, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19534829613773996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5531426201456817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3378957597953067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5825038562905132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15905337523442342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5475393821344305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5962607776503006, enabled: true}
history:
  - [0, 0.0067346770049018425, 6.734677004901842e-05, 0.0006700919012848173, 0, 76, 1, 6, 10, 0]
  - [1, 9.904085575119352, 0.17061984689909157, 1.0182986052498513, 0, 176, 1, 6, 10, 0]
  - [2, 9.904085575119352, 0.6677499584043186, 1.6136224317793175, 0, 200, 1, 6, 10, 0]
  - [3, 10, 1.0309473290157494, 2.0559517670590552, 0, 383, 1, 6, 10, 0]
  - [4, 10, 1.4960394329441076, 2.233315500472008, 0, 400, 1, 6, 10, 0]
  - [5, 10, 1.8367024976344235, 2.6516361636915464, 0, 500, 1, 6, 10, 0]
  - [6, 10, 1.640728690494208, 2.2361310528787324, 0, 600, 1, 6, 10, 0]
  - [7, 10, 1.7672283072985844, 2.5026278717863097, 0, 700, 1, 6, 10, 0]
  - [8, 10, 1.8054250000784946, 2.2062692172503398, 0, 800, 1, 6, 10, 0]
  - [9, 10, 2.1961054297484326, 2.8721616962794116, 0, 900, 1, 6, 10, 0]
  - [10, 10, 1.7349164411486218, 2.5683375150553953, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 1.8119753298115497, 2.4170352886315913, 0, 1100, 1, 6, 10, 0]
  - [12, 10, 2.090196304145139, 2.721627525178409, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 2.0383022127886465, 2.490200537037163, 0, 1300, 1, 6, 10, 0]
  - [14, 10, 2.368987447048984, 2.963852371769343, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 1.9590133222340393, 2.80218492964995, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 1.953718077601865, 2.3774082099232023, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 1.9862413876411003, 2.564798796383421, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 2.296548370515702, 2.5125571561338482, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 2.1330188558867595, 2.5058529277435846, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 1.8271483131731205, 2.4826361141355253, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 2.1548459838605716, 2.684804744328792, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 1.9239218250311212, 2.5824098631469563, 0, 2200, 1, 6, 10.01, 0.01]
  - [23, 10, 2.0430908162845856, 2.8388051029713894, 0, 2300, 2, 6, 10, 0]
  - [24, 10, 2.391363599227917, 2.3593636571773007, 0, 2400, 1, 6, 10, 0]
  - [25, 10, 3.0374871210033585, 2.9363926064710384, 0, 2500, 2, 6, 10, 0]
  - [26, 10, 2.110589225353053, 2.684913789449403, 0, 2600, 2, 6, 10.01, 0.01]
  - [27, 10, 1.8592984860066393, 2.478862172908722, 0, 2700, 3, 6, 10, 0]
  - [28, 10, 2.139990344645488, 2.4974162615800735, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 2.1929655485278388, 2.6599344677451446, 0, 2900, 2, 6, 10, 0]
  - [30, 10, 2.488059681292091, 2.7406016858242297, 0, 3000, 4, 6, 10.01, 0.01]
  - [31, 10, 2.544485892207334, 2.720211486619908, 0, 3100, 1, 6, 10.03, 0.03]
  - [32, 10, 1.9229491973835733, 2.433241265109081, 0, 3200, 3, 6, 10, 0]
  - [33, 10, 2.0427738703224954, 2.483271985450536, 0, 3300, 3, 6, 10, 0]
  - [34, 10, 3.1564388911369186, 2.9870084104793273, 0, 3400, 3, 6, 10.01, 0.01]
  - [35, 10, 3.0397226410676375, 3.355864502179325, 0, 3500, 3, 6, 10, 0]
  - [36, 10, 3.792264332009802, 3.681017183176384, 0, 3600, 2, 6, 10, 0]
  - [37, 10, 2.839532878723318, 3.423132591136452, 0, 3700, 3, 6, 10, 0]
  - [38, 10, 3.6250723719424776, 3.4701763401037753, 0, 3800, 3, 6, 10, 0]
  - [39, 10, 3.874778658283642, 3.620595034008009, 0, 3900, 2, 6, 10, 0]
  - [40, 10, 2.875529574169144, 3.301892745038457, 0, 4000, 2, 6, 10, 0]
  - [41, 10, 3.0361262253337027, 3.2647016732814715, 0, 4100, 3, 6, 10, 0]
  - [42, 10, 3.607571954492192, 3.4775238451501713, 0, 4200, 2, 6, 10, 0]
  - [43, 10, 3.2446471004318234, 3.412642217750671, 0, 4300, 2, 6, 10, 0]
  - [44, 10, 3.240354804303638, 3.371704927605473, 0, 4400, 2, 6, 10.01, 0.01]
  - [45, 10, 3.012821054489825, 3.1091515227890065, 0, 4500, 3, 6, 10, 0]
  - [46, 10, 3.0877212982068905, 3.3356027690721324, 0, 4600, 3, 6, 10, 0]
  - [47, 10, 3.124631449313802, 3.1621576034028265, 0, 4700, 3, 6, 10, 0]
  - [48, 10, 3.041374374745373, 3.14018587641495, 0, 4800, 3, 6, 10, 0]
  - [49, 10, 2.744023205571874, 3.016649934145771, 0, 4900, 4, 6, 10.01, 0.01]
  - [50, 10, 3.020277787651555, 2.750668716581286, 0, 5000, 3, 6, 10, 0]
  - [51, 10, 2.7249529264077976, 2.874891882519775, 0, 5100, 2, 6, 10, 0]
  - [52, 10, 2.7264599703304673, 2.6953965797241177, 0, 5200, 3, 6, 10, 0]
  - [53, 10, 2.99077576736258, 3.15830280755688, 0, 5300, 3, 6, 10, 0]
  - [54, 10, 3.520274662480083, 3.2892707933125185, 0, 5400, 4, 6, 10, 0]
  - [55, 10, 2.7913185284063906, 3.058981994679923, 0, 5500, 3, 6, 10, 0]
  - [56, 10, 3.3877725801470207, 2.6662320378497077, 0, 5600, 5, 6, 10, 0]
  - [57, 10, 3.259360105462006, 3.0158239274225376, 0, 5700, 3, 6, 10, 0]
  - [58, 10, 2.8755110059944538, 2.702197244059611, 0, 5800, 4, 6, 10, 0]
  - [59, 10, 2.3493206646799547, 2.6075877176036886, 0, 5900, 3, 6, 10, 0]
  - [60, 10, 2.670658279096509, 2.728622263889886, 0, 6000, 4, 6, 10, 0]
  - [61, 10, 2.59712932165668, 2.84095385034293, 0, 6100, 4, 6, 10, 0]
  - [62, 10, 2.4845168346804924, 2.6593166441197496, 0, 6200, 5, 6, 10, 0]
  - [63, 10, 2.5593593009318822, 2.941203290000849, 0, 6321, 5, 6, 10, 0]
  - [64, 10, 2.1682097193425123, 2.337288759018073, 0, 6400, 3, 6, 10, 0]
  - [65, 10, 2.450118618676132, 2.220136191099605, 0, 6500, 2, 6, 10, 0]
  - [66, 10, 2.539794192020249, 2.796664549162762, 0, 6600, 2, 6, 10, 0]
  - [67, 10, 2.370077874195078, 2.662961112228417, 0, 6700, 2, 6, 10, 0]
  - [68, 10, 2.6243739191022852, 2.9599742519900447, 0, 6800, 4, 6, 10, 0]
  - [69, 10, 2.251930908028228, 2.7831095682882254, 0, 6900, 5, 6, 10, 0]
  - [70, 10, 4.239123493421026, 3.821781449072771, 0, 7000, 4, 6, 10, 0]
  - [71, 10, 4.335483779080515, 4.087165320133405, 0, 7100, 3, 6, 10, 0]
  - [72, 10, 3.9537650090469163, 3.431855547074886, 0, 7200, 3, 6, 10, 0]
  - [73, 10, 2.6872900608787216, 2.94948956604538, 0, 7300, 3, 6, 10, 0]
  - [74, 10, 2.290951898261703, 2.548418602314911, 0, 7400, 4, 6, 10, 0]
  - [75, 10, 3.435172818848399, 3.061171333389061, 0, 7500, 3, 6, 10.01, 0.01]
  - [76, 10, 3.1338434085436835, 2.7167719112035202, 0, 7600, 2, 6, 10, 0]
  - [77, 10, 2.455931322723615, 2.9383564505851885, 0, 7700, 5, 6, 10, 0]
  - [78, 10, 2.1586194050201173, 2.4858471838097516, 0, 7800, 4, 6, 10, 0]
  - [79, 10, 1.9840905282739778, 2.381434607574251, 0, 7900, 2, 6, 10, 0]
  - [80, 10, 2.0741136963393463, 2.215858158865676, 0, 8000, 3, 6, 10, 0]
  - [81, 10, 2.571901852801499, 2.596777744492039, 0, 8151, 4, 6, 10, 0]
  - [82, 10, 2.4804918423215425, 2.5673325717948554, 0, 8200, 5, 6, 10, 0]
  - [83, 10, 2.3131344285463893, 2.7085649593254773, 0, 8300, 4, 6, 10, 0]
  - [84, 10, 2.697916016629805, 3.0021967221396677, 0, 8400, 3, 6, 10, 0]
  - [85, 10, 2.3116665309018507, 3.0659652029817708, 0, 8530, 4, 6, 10, 0]
  - [86, 10, 2.7621467283765124, 3.3577850204718858, 0, 8600, 6, 6, 10, 0]
  - [87, 10, 2.602774948891138, 2.905042195258843, 0, 8700, 3, 6, 10, 0]
  - [88, 10, 2.6617676664452348, 3.095920253189338, 0, 8800, 3, 6, 10, 0]
  - [89, 10, 3.080417999551027, 3.360012134440457, 0, 8900, 4, 6, 10, 0]
  - [90, 10, 3.3707403089617265, 3.432180489496724, 0, 9000, 3, 6, 10, 0]
  - [91, 10, 2.765978480628692, 3.3807112006133204, 0, 9100, 3, 6, 10, 0]
  - [92, 10, 3.921774147030998, 3.540862735051058, 0, 9200, 4, 6, 10, 0]
  - [93, 10, 3.288600914598738, 3.2975531121686883, 0, 9300, 3, 6, 10, 0]
  - [94, 10, 2.8376323825537226, 3.4317838553239004, 0, 9400, 3, 6, 10, 0]
  - [95, 10, 2.689406357916584, 3.44885310823193, 0, 9500, 2, 6, 10, 0]
  - [96, 10, 2.0318288623677727, 3.0788870415304466, 0, 9600, 2, 6, 10, 0]
  - [97, 10, 2.150491100413713, 3.197454783250267, 0, 9700, 1, 6, 10, 0]
  - [98, 10, 2.348386816493101, 3.4619155526749177, 0, 9800, 1, 6, 10, 0]
  - [99, 10, 2.3684009502980015, 3.3932184582293847, 0, 9900, 1, 6, 10, 0]
# checksum eff3aebf5e9c4e33
