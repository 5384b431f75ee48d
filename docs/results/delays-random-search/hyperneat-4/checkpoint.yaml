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
  selection: random_search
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

rng: 15739162962510543280 6897538506835690513 6552404799622194142 2517159456593310401 14501860087473713904 8591211911964658613 10281944248217597051 4182241549800921672 6216220974153635780 6962845097393570267 1380620402685220616 5403500368707457190 9728132340912199454 10989934376119119755 2872398294289353232 4386427161878606603 14175149566844342661 15454156036768089334 12770537428325198951 12870906730830565116 2801016522695713871 10191511187187643263 10496671703206496330 8350542842961351740 1889746035896275495 14531254665436645796 130765209908353516 18125001148580931555 5184514811418341327 9909971066290195729 14031178259555636985 3488740360190351367 5824473605802484657 6216614746213400734 13884584038561270416 15313298227869061055 1951786678614720892 14714398269205790146 2326682948450522262 9496169708709498579 13628968947288318568 17138103079387135859 1929945562716869397 2160828970075119571 3603845010621433586 13406704428212704119 17792988444359643622 11316681262560476981 9749943964289523393 13923819679077005626 8763445146552673724 7440017843364966105 8825455428913439073 3394832629031012905 9923426090309337817 12857369257410220728 17476042721111494810 5404450438946473686 8619042528432751693 3083894222305748911 10564821103008019711 16207806040325390495 12098194350917749165 16921338690302411578 968187229756001065 9904049247833045385 14000737049796729144 514032731400793469 3255058614397670620 9728323924774176094 3479259017230267309 4730271565244982308 11493519319033708519 4105622892565638398 11014200924446973477 9324564048310623485 10476618244994941405 16408144068817984306 16327426469043065375 18049564109123203354 17998071430431904340 13491732223580114555 478574938789786719 9689120615936015409 11580545902799409334 14921689742683645986 2532929554559694965 660280736720897502 10837774924703367271 2976728250725679384 11615512671281598604 12264792541043687685 5290051769955392986 16848261149670526516 427078165504616167 1782010405183813810 4045985381999889091 5060884604019220672 6497906162598108584 10839933226078234458 4379462483142441643 5859942677451477107 6349753639989354339 1906221950805200602 6526665481265972468 2052251812095419138 3453849731639205592 17509542387890013141 3668161078512423623 15567254785132186015 8695701271970207598 11215230679331947522 824643408078536880 10744453145416783649 88772921723840667 17201019306156019835 8367413235140732059 18280687860260596028 5251207041025234847 6997970763822372127 12395692425527220031 18167494620360404001 4200747896204667951 1104959826233856906 7290387400048352157 11724290002181745874 10344425059637461058 8758946667625500246 7470563034425836621 16719985684121442365 1888748545487304054 8102055885459472502 14537566040036227626 5184665313639680278 11193337450004859361 3452001062878825253 8187986045622967416 5435178747179922223 16873064790020695193 2622353771327842237 8078546721153999664 15734400846690253502 722644225158946696 2168352102102183478 16861229313090243014 941050809741229229 3841159156322868412 1107529936159917579 1135153767358921901 4191163504647263621 9729478405257502381 12748342366781620476 3777041777290116897 17474232724034836147 10865667139883205425 14963361732226831115 2030398588887013654 9718629428606422757 5771729852365402015 13841768328235140461 7380571137999508769 15804390669850242140 12547449076689773734 15877160521661054858 1533101551673471488 5348841675444599885 2756495420997864052 16546049091736518430 9196336281302362659 8224015269938183577 2635244834146131936 14153695363946573148 187356849039848611 17044324318650307136 14775594178393068342 11629598704230918551 15697425993541454045 17033868760024297636 6374283720861257497 12678616254517431402 7677533787148377347 5990532456312927696 1687239403603574100 8953456411937239796 10943342365422288783 11141389580571929208 12976873999771191451 14039365123474313677 818207159028644091 9877907674083410055 790490560006355272 3745318904831884516 14522000673463257745 6157061438199444854 4958561490952090477 15419584638704681182 4138508796771624324 3444386420231453788 10521690900246611562 13887780774938097589 9843849209153642136 16529703977875973442 14059577793662182165 3604123347553160132 16827175230523096014 715712627251099553 6071098589652039766 6826634052433269519 14314086225667257474 17361179131146606385 18164264696413282421 15563027507933006824 3842464988385559447 10623562881114172219 7754417206513550001 14185118829094896015 9584640012307042109 6814191369945786363 13290118942390815897 7191076044702028065 292395380969491503 9261484492320912554 16499624031776112957 10049030709922690028 10908850952642250922 12392462503889210114 10371592803540405035 6378278933046688179 7577983314590340561 4377639906976503797 4064902475759449594 3764794447761893678 5249718871669096644 15456608420955622070 10528606326405052891 13684602688144612686 480534493584354051 12732411121183431063 8963238203848836104 6071873009883609140 5188630703176084510 2471448520825309407 13648459615104502529 12011517440547259470 298500367010378553 2042434425229280188 4690821421534915868 10179309181335110673 11779344286284445699 5800147776402809392 3355723221677273564 13484173803895263826 8294774230885278507 10313549034421845298 3827784726858449009 1560147627427766289 3377951685069590327 8497610749734393865 6310204098825190744 15091734073876893324 1893719118218010060 12652069551913529296 3547740463403486934 13580809799582939849 9590595864346240770 11194185142507862623 910136634680990021 8566935743028625504 3221722314089591323 528405216859873551 367515422600103625 14043400274536758711 13808323938031989415 18124026102379259079 15126895273904695688 6273835341419427863 7077180593355666373 18037033746324370635 18391353560668260954 17523618442367275057 1658607376847636186 2756096505051559146 16640506185161871350 13068999975929996902 12399193984255924680 14892107114026871386 792955718601617737 616477347638050166 17977805490575305652 10572016321338685185 5272865062230697745 1070621479043420237 8724803323924616489 8883775772536388114 12898818640811341453 18079849068038449365 18319679532676638205 13656606474435382218 11912964357710083128 1766594467385774409 1415723175508528609 13843370428210618636 9928365093142698596 8867618626107244062 11320818122844983626 2789428048891364201 6289186336394305902 13752766205570151990 3429851712077007940 13601119523992632873 11028486981659339912 15570687244518535123 12
next_genome_id: 10100
next_species_id: 1
threshold: 6
innovations:
  next_node: 7
  next_innovation: 10
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9]]
  splits: []
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5945219337955094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1284697836067219, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8388415860281777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18899259809386115, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07608057980526084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6999615036690936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24276872247898562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9870587672683775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.910393254068713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0325811902630182, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5733729862049288, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.874553452540962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6946730919940447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3581228852447611, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4946412945123957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2143066893248915, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6077143545133732, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48281561080347357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2915191342693302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9018960530535873, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4848678140029301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8073257791806558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9091351063374558, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31581564917466287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.732845579952949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1097424081532068, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3530956047429348, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9072548853886211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8949856653096195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07167620424131416, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22002813544039723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8177817148245046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6363589691081499, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7994569041598916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29519170385320215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5388819589253919, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.899378832646295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34480642147818297, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04599278893209591, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9798486302493723, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6783866476165492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25332767583479265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8998853636238864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6383676102623745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8593456606189238, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14002976444771464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5756496949885146, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5876632719017789, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8518964167746061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6816610821798925, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8664659596204438, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2493317482608126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8042575862109302, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3804587190141493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5105675165716546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46539687166598664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08986277895053507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7614974780632149, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37456882286691284, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7141285500715315, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9787630261450038, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.983915646068495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06882062617883067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9876457703799904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17852582531688044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49895904703100835, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4633372789928183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3210653587527321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6091162523068054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852279419117906, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9238935952774461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2856527617344806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6630943254199742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06840005110768965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3342481642788069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6820358874385835, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.00035438960323785906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8242103688350801, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24718938626076592, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06840789429703609, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8904737211480394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5781128234221664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6259016619857456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.42930372134393013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7697243081647751, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9747726502552663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9952748607528921, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9417596276450595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7521735841922175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1131922439032278, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6298339254526479, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.62212414422037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5781501914808731, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6850028487660562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5505614454733596, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19036845088230425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7825569813667506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020636555175044258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6459395304953208, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3479252499465988, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5814935705484625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3860775016521336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9400775117269355, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8016964525875792, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08229721397472334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23312415662325425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18389778969060755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9208756656495223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6859017989780003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19946950355346948, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42339044080112953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8924321081317961, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.759198416133237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7018312774798623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8179524312799684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0969022502045862, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7856973472167463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.32870093955401347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9929736023311087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.043759120401685614, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4376235027585029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8055580137201575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17166191375250528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.003738886493540816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.869431691413538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1040986052322459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27115093710081273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8175967479039192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5175178217520822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.28616169195946184, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6214152631176788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5991175933069663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.693588362695291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3619151016438409, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41051434660523833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10809618767379559, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3953268982029061, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8675252360485044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.961222808458936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6331576620293593, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5084474884647168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01892049546634289, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.011766035690713883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5340689028599468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5451502542768858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36670962436945853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6511790120314296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9824567808067732, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0644730945555394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8168156580192851, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9314211413878573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5513473238443674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4486189708505961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5624809079307871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17723149122425785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.908750298977788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6360573466820794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6658578377779985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7363343188533937, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7741441317714826, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2690098182214542, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.48026430582165425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4575894498390145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08474857085623366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27194674710617384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35204025789852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.013844697316611754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28484116428859796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38907958017867394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04383362403147584, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.028502454812851186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19048651730974897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9755284466696279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3918671629409931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.627415321584891, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7921850109267794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9510955151868623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9287455004898482, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46910057363549007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9230408344214143, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.222192220304539, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.669134508948342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15091508651158958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3433107345288775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9844770349671976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7273090229669943, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9350888454734454, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.044696422225714016, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6908701722072295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21864842641212978, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7657221234454559, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9307150010412464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5077260754572916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46338274236019417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8005977656232279, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30776089682077457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7152329054575155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7840593857220741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8703606647228539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3791922096893863, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3137959421628236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.38203925912032877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.30890476208264217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.822249290032, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2559377767029094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.045705320200811306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4689653411049872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.805855346688207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8655904486497301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4714263922434254, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8334819146437977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6192591588772167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3469949576610094, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6886966814865305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21042252206015033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28522280901890373, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5549437183240498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5737766052728868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26560158893834296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7604399602291871, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04689890631329785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.515407614786972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3014176461877063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8862259860387338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8689559642696281, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4940217763722765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5757909595163049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7346610469117445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18977134441693622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08013848978060678, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.635630137582033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17532356915542402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.826059936001831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03846799526923572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7421193521355578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5285942209934815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.263172986769449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9937753060118943, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.022876821436567996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09217865543355752, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7727762233018491, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35244390138831716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27288597700302875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8113191300384686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9147798284606568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6299755876730828, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24756365493854848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6355568006270935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13768252554586713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42590642589681704, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7062641069476645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9897579706935662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2593985302849662, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.053655881087602664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03139343794969407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.29411371901682704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11880749102052923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8748224299012706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9391959256098656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.844006862800111, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3715554987043188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43237420882996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6574790395175842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.503018728625519, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4185953411498373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.039642896674603856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7576744283595422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2061824897942659, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12216817934950774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4910000583037917, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36689203549228977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4149372105130973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7289151454298628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9338060038659761, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7576432503017567, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9862362398717386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7934054394478312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1183304035314745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4455020349035048, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5356893148408619, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.642850416998185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9527541445911785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7834877204486719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9523950402707797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5298697528827307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7308538000776836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4906332267702944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9686981748954864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8542986033529274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7066514645392763, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0642280762479217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1606109070807411, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.029178647964839266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34855851172067287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8700085387873482, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33037927786057875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19171659829782706, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33298210583784393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.648734438571057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9687139941748804, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9318385018787123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5658325160044264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8606134725246837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7643587696661847, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7107353314619085, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6429654215255269, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23454343657976384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5124512501421778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16963707616233226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2089696018367233, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5393053467076028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9083526743279788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08095269942018102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.571464299430845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3950333599756415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9980829414845938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1625974581533054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.990909079094872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9148679229782459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5198406469724013, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35994084524103465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2824474099018628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7160320915384442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.816171521935539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7530523949178451, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882217472671906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3712544745559323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1843009784751859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.560947597760052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3027477287414557, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2513390075636437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3977815633040127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09208954118639423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5980112764239864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17568247597501618, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9316084626732972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8616482491107174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12961749181000526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1946197063700943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.018737956290052926, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6485672731030918, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37414129874801216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9702984701222539, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.516425891932508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8261364620213463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.857276542826773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22541240438110366, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1800004228687353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30347914454507685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4029698386617966, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6794973870488519, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7549195315602402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29217548529967674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9196493131953125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2160226181200331, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4968441426395722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6126407179853515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40262868966742293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.933207082263974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6037241006325016, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08025535872244349, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9539357580748296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33694526027271254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4534394765698264, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.44567791373449706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7969551738596834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33251260343641076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7713723457280135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7641933890964396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2016231706441174, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.995851578898669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3716559543706419, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8507539415352263, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5034163095619284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.934238378191047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7642820512673669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46995695291572304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39799051345628, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5495350264013055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5977528748372944, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1459263157007018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.060462288735327885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4740133126287198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.042617593442293655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18355069364407584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5945291585235866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5927011529415045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7653799943652804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08089464294568982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8776682165925431, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7301718129912926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49348396689431184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9439845661368584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5072834167536533, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6183428093140901, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3995175357023113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.011033584818614495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5701949217546913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32152480405769435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5253866522101032, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13219148486689947, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6492878295881965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8156071890144472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9202140995477708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5867156257476567, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.788742918189931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8231808842974231, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.046869941175423646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45812261340072347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23340845013561773, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8731534224720909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9201760508836705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7273992544885581, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6617994400038407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.006600817007294202, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5015943042574267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9022761833612991, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9007399044450111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34366310433764946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5511431085013041, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5821936177073539, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.055956399087873976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4450800182059247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9096543346754806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6544523062337866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7321839486133253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20613562614348457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10391120576161894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35376704451746854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3921015198907378, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9353704411806423, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6396131328354426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5827234848978935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8929730753516223, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08398012233294017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6034104768257536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8372270563517421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25458637784950877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48896211594830663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2769835393293265, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9840035247545573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20070645964983735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.046441812073333866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6961112999826125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14509825183819136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8087769053851663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9912603178443327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3996125801121837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1403924555740974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7677981696530218, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.532222448735648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18200008562475856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6310812749460166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5241837348847831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04398543662673826, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7918394587757576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.587386191735171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36366679230042287, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48460447092928494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9828719116870352, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21673200812155713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10309156216433735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2684668949747473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2996903659117822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4817911168320832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14041314596976728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5700067742294757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45023727009896564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9252424885609012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22434957320092686, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6606760621950207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8321584714079713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4969265687138269, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9366705004165825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3348857657706419, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24761916742417278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7575061524699946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38679345930250086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24755225387205493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5060869442649905, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32145479169908686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22284930489773092, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9639580430230901, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8277602333296004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6864195925746328, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6091614680316224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.593458579913972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4512296844706085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4489770868646292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46327194893077217, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16226540214136964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30876507802553976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7451292083806536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6865830949584613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7869612436940014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1812400222119439, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5638749990447038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6122171502609621, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.546483925040328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8796798366012486, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4519836161175501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1556108297458445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14984945878340095, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06696423135661012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8016886914257348, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5515391071994178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22003083720786298, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8160490955531268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8421656131446151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6337469684948769, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.011991332009623212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1316558627048765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7469017489286125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23346981731294703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11572384291583604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3322832367645736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49218237832733314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6574271473370832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4837608077245441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2699437730620269, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.012062536322949624, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9207466739153636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8125890224551382, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6683620221408011, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5437302302080942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37951206065931786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26872751260155336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7392034120109858, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9273044562908876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16970040315012258, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9520913715481516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6165327432075611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.013963570325945307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45639613108914956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.289251475774845, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8652654227538619, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12070170667043145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.876453816783233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6927664644094906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45303708109802177, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0924541857141532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3231571345908706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20391180916342422, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11750737982219239, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03336395794992808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6974630297782982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9357921318145905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14392832493608632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6007825607636701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10176280258489645, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.545542496747845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0181107938633418, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7701597043760484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10860523303265168, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8728318907317127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5497598926536096, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.763684321896666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.715017732344801, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9777818306735793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3753015223247631, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36412072462932055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9732382549779697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.49071085963830363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1200051587004538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3215710803774614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36920702373706904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4809724618095155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40899460958736333, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4715695893813179, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22933297962843602, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.010966018257468901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15996090316246514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03895661399401029, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31004426190589873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7599688571539496, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9375047917531161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3895046464159311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9746171206499115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.021551121194472556, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3811115889642578, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6664161791170742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10455377670421795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29929704840007765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08239059336682275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27660906847439626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06193095807872684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.318576694655371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7039096329041037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5242944637963425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1776526619954788, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7251460720260063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9104870782916847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43563739123369505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08806631015046062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8664813488010525, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.906342060968742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5507434845688979, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8386965492423035, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8148514086495982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5467265913958717, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8960878231159817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2410341135730414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3265794639239441, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5963552656476125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29145262137411954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5669066443893687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21850670299357478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5622594079117167, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38442081925099236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3839949212079763, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44096271442470947, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.873402529014893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5141117964286159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9048714872472476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32916326909290206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8653979396826101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15458477044456775, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5936043482353406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7413907765445804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386011307442587, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5482041150160937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12984966864829395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7297333569757984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49786481639081237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7119834871281074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08476749931928396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29878095151666684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3599843018145641, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3739509611784424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4658041361451717, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44096542153585805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7211945857225697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6934785054526291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9212919113817668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9662036524236461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7116242803311232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23880243293315995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42893417075568796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6719283714613571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.152751267147351, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04284225510638939, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5994506637286354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7219850920305795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8540317752176849, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5789288609378509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39748084871924605, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30676199982789965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5663402481011257, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22292273274334673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8488725435819513, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6608703059353402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21922934106504655, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8462246023921631, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15899223961153353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23710974437834564, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21129496333304854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07713592561432248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35882494511613383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6536169233977129, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6009565923155786, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7655511568222879, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8908055472434067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8091576472865367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7234733890663845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4032906072319853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3413645734168633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17712492510915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7444650734588909, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7402227908800965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3119223381710192, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08389201931404244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4935003128119888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5772276774454035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08176239982795375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7716914637922128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3709367150023404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6303068764648232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8042921922986854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15190002445186646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18454277556393484, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6796760382689622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.030731918993315288, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5506846043051767, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4606538173009218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2809317581259547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7215639902864557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8179193441712633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15729940104143347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8545782558130701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3808091939695337, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6448520793290535, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4803273585075336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5770649189616126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14886158261861615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5501197968521858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7102024018555257, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04595374122206031, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3463019125876423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49239521081033155, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5388443636196756, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1761461459962319, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.021235638112391264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06563710930261224, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.28090868105360944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17597071131978104, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11658187412718046, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08703418838100418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08009689504547723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3308782307248457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3878631898291889, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6868788179677527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6460130313589394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2007447165420373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06042377867599136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.276871961350593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9007979247304492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.738205270821805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48775469597653287, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7656867398029967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8601129381331565, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8546280676444036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4880890362367183, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8218033574932642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5685605432177208, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12823767459357316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5130709022699884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49092253236242933, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5850570386044922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0562011726395375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09674108795558478, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5059558301217262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3264440618730293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9162882285602916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7300824968243576, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48274699706994717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5762937192925501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7747221487209115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5018504351583808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8634030897825418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5928243426708208, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10187678658720656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4435903798680143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.885850920220804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0008719853478948991, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08690769224363204, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9323652863915228, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49052254536193174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23120095715450817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9670319034392929, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4648974301604498, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20911166768627676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.960484742384635, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9220604035907458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3455824451584104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2800162721484467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4022455998886878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5689303621786337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3370087327066691, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8589962742787958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9110633804862913, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2914140646783969, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3689563101903792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36450199246530013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0592829169943514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9873521456287682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2382879720019464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44862040484702836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31478752065685334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19851614460868738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214006072530151, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1736118104907609, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.772449287560868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.750603570596996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9974700936132188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.692871631104752, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17048050045127972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14008749212450566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23980827847369102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23883019348335477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5334927853433282, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041879102661574796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7743324696238878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16153841325961205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8854221881333226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3917468483713884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4122580583768234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6998357116102762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03978087553323095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.700047404615229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3583791877657161, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1438516484531518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7107331580007166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12249590229071439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4583777203152153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7717176403281665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.029246314217763247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36260319300294164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24476177135385968, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.01604226033715417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.057454409215729196, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23178661405910894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.664984843469848, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10655712167706932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8384209407277792, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.903515949972566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.544652837964047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12731208176338127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7832822604390304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.009578533032872816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5634280369405482, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12750444363277857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8971813418371237, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.349334703106682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7576269301526259, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2952722449982621, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6412167361904832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7597288534487285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898758786811346, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0572246876826088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5497850494672394, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39836591639078534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5178751883959094, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7961106474843465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6618339727225098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07581915702658715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5111166664601519, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32692928006866473, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06235298693880886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3582514719282033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4983221940426401, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27466628628096346, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6941243901648535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1857357398911037, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6037205282387941, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2869301720374233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7293487355888593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7183059244620837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3377826176263341, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.522673462238403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7177430437856713, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32063167706730056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4827016679815912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5586305169991814, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.669842437257091, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09825804580277908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6779821347617463, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03177959297471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.750131524819502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42297395902904333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18817959631615744, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.31855687034834856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16847525939354835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42210424574315586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11315886782770912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14840854649180968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.543154506728434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9671298850476198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48620092169475626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.673696942753415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1268751042651326, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8489772873686379, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.651422941933127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1513748209066852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15963177304427845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4225332838700875, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7266713937894649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1252490656345373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6209016490648878, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28567516114089786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5552436674221111, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8915461957899486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25215580777393964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8348829751778948, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29483466690758475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5741162054641686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6537604450502226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.687055692720109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.37245816766076034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2486210109947924, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7123873659830098, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47504695339969016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5266634598974258, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8990402082013347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6384510276334836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7184661099296104, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37337046683649255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3035205994967505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5977567059201869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3879439478792235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04106786936434492, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3628372537125548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8873955704308976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44667958375595096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5798641299574261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16470558709272853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9663778616317582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9871572383092997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46894293403401655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17104714598955728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23801668466891068, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5060730361221388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2297196063955247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09504344327283132, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7023014498698352, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5722872678966351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6315732157420682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5861664921485676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05671826225625254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4958386715004759, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6598349613702907, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25599140389535435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2510253077208757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7890345301307924, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4103164774005692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1515530182654099, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6026424747984565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10034310211368491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.709569077389488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.706218815034426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7321310141402491, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16632771423337678, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3204153459467527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9309257712884333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36540486638065084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3708421381145053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6512439147698086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05536933564318591, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7512096756348772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35331117079389296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6560690160034128, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4244941439300145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06066331663230917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4863140188801225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6782021463223353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9585776754640434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8234261174215991, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34111867316947997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1925887662250727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23663372138713545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4362299574536461, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17564791419824854, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7274454415861595, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5131285068823352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8344162876019483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09404549269669027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6545963118350984, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12138866583259222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36844511630758303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8746286882327428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42237816821550833, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4788076039968727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5072896306171053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7367739966794304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.989848564395017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8460110705911847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3308871094791834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9621572504861691, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6626751525493184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27508824844903246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.01191758886947003, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5568642272441049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8761911609333983, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19793283838271147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6107191180025437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7303316807983657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.030595122380177697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9280144374118338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.336189548198774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25857575872130334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5679733514257934, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16417146101526625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44456816160667345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.747087553831632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5421466869703111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9791850400135298, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35250587391304977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.885029772522874, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6078880995220846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7116355560589087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9677904849810315, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12113192112008742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44615740069684073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7967962758265994, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8058707124018809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6780849492148799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12616913673659558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9672627089480317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36755027406452667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8711274089819465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8720091749313943, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9458425963070984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7412481690210093, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7522152807315134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9916343137350903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15818954382576167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4427242877885942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6469787356178027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3291842405396239, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14850117247992456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6506061917553505, enabled: true}
species:
  - id: 0
    best_fitness: 4.0480101659186045e-09
    last_improved: 27
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9920
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9054411073829443, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.35991091267404496, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8383869639046932, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5334703647989545, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.19128316012218027, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3748457881661873, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5669280915933703, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9460276420137483, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.1591308947030079, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.016758773433684704, enabled: true}
champion:
  fitness: 4.0480101659186045e-09
  generation: 27
  genome:
    id: 2719
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7263050822445654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070134627022745, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24650064098870605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.536309724526062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05571081931054156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8227000220907588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49782946230159353, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8168873721563288, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.819660535145688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8588255601818207, enabled: true}
history:
  - [0, 1.2678464158777715e-200, 2.116739798616919e-202, 0, 0, 74, 1, 6, 10, 0]
  - [1, 7.709365596537097e-119, 7.709365596537097e-121, 7.670721916616385e-120, 0, 135, 1, 6, 10, 0]
  - [2, 1.2081585556630302e-39, 1.20815855566303e-41, 1.202102584917594e-40, 0, 287, 1, 6, 10, 0]
  - [3, 1.5953395012257956e-198, 1.5953395012257958e-200, 0, 0, 377, 1, 6, 10, 0]
  - [4, 2.905684087869244e-36, 2.905684087869244e-38, 2.8911191636305014e-37, 0, 419, 1, 6, 10, 0]
  - [5, 1.0132761401164784e-118, 1.0132761401164784e-120, 1.0081970297357829e-119, 0, 545, 1, 6, 10, 0]
  - [6, 0, 0, 0, 0, 600, 1, 6, 10, 0]
  - [7, 6.021867757084318e-278, 6.021867757084318e-280, 0, 0, 736, 1, 6, 10, 0]
  - [8, 1.08115370205038e-36, 1.08115370205038e-38, 1.0757343511214417e-37, 0, 880, 1, 6, 10, 0]
  - [9, 1.0807250535837221e-265, 1.0807250535837222e-267, 0, 0, 906, 1, 6, 10, 0]
  - [10, 7.672832134654617e-250, 7.672832134654617e-252, 0, 0, 1001, 1, 6, 10, 0]
  - [11, 3.703156688436596e-128, 3.7031566884365955e-130, 3.6845943826317615e-129, 0, 1153, 1, 6, 10, 0]
  - [12, 0, 0, 0, 0, 1200, 1, 6, 10, 0]
  - [13, 1.6840313275443342e-43, 1.6840313275443342e-45, 1.6755900146005946e-44, 0, 1359, 1, 6, 10, 0]
  - [14, 0, 0, 0, 0, 1400, 1, 6, 10, 0]
  - [15, 0, 0, 0, 0, 1500, 1, 6, 10, 0]
  - [16, 5.598245394172316e-71, 5.5982453941723164e-73, 5.570183837041436e-72, 0, 1625, 1, 6, 10, 0]
  - [17, 7.544711639120253e-18, 7.544711639120253e-20, 7.506893297516748e-19, 0, 1787, 1, 6, 10, 0]
  - [18, 1.2608924981858783e-42, 1.2608924981858782e-44, 1.2545721952369308e-43, 0, 1895, 1, 6, 10, 0]
  - [19, 6.168958386505417e-151, 6.272405113069095e-153, 6.137859410303213e-152, 0, 1999, 1, 6, 10, 0]
  - [20, 2.2079099341170804e-257, 2.2079099341170806e-259, 0, 0, 2093, 1, 6, 10, 0]
  - [21, 8.195145317018945e-232, 8.195145317018944e-234, 0, 0, 2157, 1, 6, 10, 0]
  - [22, 8.897514137577112e-63, 8.897514137577111e-65, 8.85291478836777e-64, 0, 2279, 1, 6, 10, 0]
  - [23, 2.3009883764618333e-91, 2.300988376461833e-93, 2.289454527507882e-92, 0, 2364, 1, 6, 10, 0]
  - [24, 0, 0, 0, 0, 2400, 1, 6, 10, 0]
  - [25, 4.876701553863137e-179, 4.876701553863137e-181, 0, 0, 2594, 1, 6, 10, 0]
  - [26, 0, 0, 0, 0, 2600, 1, 6, 10, 0]
  - [27, 4.0480101659186045e-09, 4.0480101659186045e-11, 4.027719260368892e-10, 0, 2719, 1, 6, 10, 0]
  - [28, 6.650710766599781e-41, 6.6507107665997814e-43, 6.617373660596534e-42, 0, 2849, 1, 6, 10, 0]
  - [29, 0, 0, 0, 0, 2900, 1, 6, 10, 0]
  - [30, 1.3540082812913828e-95, 1.3540082812913828e-97, 1.3472212296232533e-96, 0, 3027, 1, 6, 10, 0]
  - [31, 0, 0, 0, 0, 3100, 1, 6, 10, 0]
  - [32, 6.110871412748316e-22, 6.110871412748316e-24, 6.080240285458553e-23, 0, 3275, 1, 6, 10, 0]
  - [33, 4.9962727899295045e-93, 4.9962727899295045e-95, 4.971228658337499e-94, 0, 3360, 1, 6, 10, 0]
  - [34, 7.132286067253038e-216, 7.132286067253038e-218, 0, 0, 3496, 1, 6, 10, 0]
  - [35, 1.8285010427489355e-47, 1.8285010427489354e-49, 1.8193355662715472e-48, 0, 3568, 1, 6, 10, 0]
  - [36, 0, 0, 0, 0, 3600, 1, 6, 10, 0]
  - [37, 6.315265413735057e-76, 6.3152654137350575e-78, 6.283609748660322e-77, 0, 3714, 1, 6, 10, 0]
  - [38, 4.5271639261657896e-228, 4.5271639261657895e-230, 0, 0, 3813, 1, 6, 10, 0]
  - [39, 1.6135985860980664e-13, 1.6135985860980665e-15, 1.6055103217005842e-14, 0, 3922, 1, 6, 10, 0]
  - [40, 1.5953395012289514e-198, 1.5953395012289513e-200, 0, 0, 4088, 1, 6, 10, 0]
  - [41, 1.984356681829467e-49, 1.984356681829467e-51, 1.9744099691589012e-50, 0, 4137, 1, 6, 10, 0]
  - [42, 6.232120051284157e-116, 6.232120051284157e-118, 6.200881157567994e-117, 0, 4207, 1, 6, 10, 0]
  - [43, 4.74895575936303e-114, 4.7489557593630296e-116, 4.725151319941338e-115, 0, 4379, 1, 6, 10, 0]
  - [44, 5.341872075579183e-200, 5.341872075579183e-202, 0, 0, 4457, 1, 6, 10, 0]
  - [45, 7.008279587410536e-83, 7.008279587410536e-85, 6.973150145204266e-84, 0, 4525, 1, 6, 10, 0]
  - [46, 5.246943047340281e-33, 5.246943047340282e-35, 5.220642415317502e-34, 0, 4674, 1, 6, 10, 0]
  - [47, 1.3928777111519935e-21, 1.3928777111519935e-23, 1.3858958240220562e-22, 0, 4752, 1, 6, 10, 0]
  - [48, 2.5116849501081724e-14, 2.5116849501081723e-16, 2.4990949713273993e-15, 0, 4877, 1, 6, 10, 0]
  - [49, 1.9664755158620104e-234, 1.9664755158620104e-236, 0, 0, 4934, 1, 6, 10, 0]
  - [50, 5.470594505132907e-186, 5.4705945051329066e-188, 0, 0, 5099, 1, 6, 10, 0]
  - [51, 4.285526703428421e-90, 4.2855267034284214e-92, 4.264045231296225e-91, 0, 5184, 1, 6, 10, 0]
  - [52, 3.398769490356439e-204, 3.398769490356439e-206, 0, 0, 5250, 1, 6, 10, 0]
  - [53, 6.565073864649506e-249, 6.565073864649506e-251, 0, 0, 5344, 1, 6, 10, 0]
  - [54, 0, 0, 0, 0, 5400, 1, 6, 10, 0]
  - [55, 0, 0, 0, 0, 5500, 1, 6, 10, 0]
  - [56, 2.4639600402512325e-18, 2.4639600402512325e-20, 2.451609285582698e-19, 0, 5693, 1, 6, 10, 0]
  - [57, 5.233461109320742e-142, 5.233461109320742e-144, 5.207228056360213e-143, 0, 5754, 1, 6, 10, 0]
  - [58, 2.6218199626072364e-94, 2.6218199626072364e-96, 2.6086779251495517e-95, 0, 5825, 1, 6, 10, 0]
  - [59, 3.2468011382463734e-238, 3.2468011382463734e-240, 0, 0, 5910, 1, 6, 10, 0]
  - [60, 2.24647681463609e-33, 2.2464768146360901e-35, 2.2352162083142075e-34, 0, 6058, 1, 6, 10, 0]
  - [61, 0, 0, 0, 0, 6100, 1, 6, 10, 0]
  - [62, 1.5536450881439008e-47, 1.5536450881439283e-49, 1.5458573444255875e-48, 0, 6202, 1, 6, 10, 0]
  - [63, 0, 0, 0, 0, 6300, 1, 6, 10, 0]
  - [64, 5.359759234455695e-126, 5.430615647599611e-128, 5.332646980580767e-127, 0, 6473, 1, 6, 10, 0]
  - [65, 2.9505259836960207e-145, 2.950525983696021e-147, 2.9357362866341965e-146, 0, 6539, 1, 6, 10, 0]
  - [66, 7.095891514268356e-112, 7.095891514268356e-114, 7.060322911768481e-113, 0, 6621, 1, 6, 10, 0]
  - [67, 4.0878384059608195e-94, 4.08783840596082e-96, 4.067347858852977e-95, 0, 6714, 1, 6, 10, 0]
  - [68, 2.214711417718322e-37, 2.2147114177183218e-39, 2.2036100374463262e-38, 0, 6847, 1, 6, 10, 0]
  - [69, 0, 0, 0, 0, 6900, 1, 6, 10, 0]
  - [70, 4.3038785411276056e-67, 4.3038785411276053e-69, 4.282305079254726e-68, 0, 7048, 1, 6, 10, 0]
  - [71, 2.833848441137216e-50, 2.833848441137216e-52, 2.819643597595709e-51, 0, 7158, 1, 6, 10, 0]
  - [72, 3.0178653987937217e-11, 3.0178653987937215e-13, 3.0027381586785144e-12, 0, 7243, 1, 6, 10, 0]
  - [73, 1.610315694377783e-265, 1.6103633209389033e-267, 0, 0, 7371, 1, 6, 10, 0]
  - [74, 1.8034435199083048e-37, 1.803443519908305e-39, 1.7944036458401057e-38, 0, 7495, 1, 6, 10, 0]
  - [75, 0, 0, 0, 0, 7500, 1, 6, 10, 0]
  - [76, 2.675613817360632e-68, 2.6756138173606317e-70, 2.6622021348227115e-69, 0, 7627, 1, 6, 10, 0]
  - [77, 2.877956230084382e-176, 2.877956230084382e-178, 0, 0, 7720, 1, 6, 10, 0]
  - [78, 0, 0, 0, 0, 7800, 1, 6, 10, 0]
  - [79, 1.8937013049237577e-95, 1.8937013049237578e-97, 1.8842090080315516e-96, 0, 7988, 1, 6, 10, 0]
  - [80, 4.299403496005239e-201, 4.2994034960052387e-203, 0, 0, 8087, 1, 6, 10, 0]
  - [81, 8.890210081046026e-257, 8.890210081046026e-259, 0, 0, 8146, 1, 6, 10, 0]
  - [82, 0, 0, 0, 0, 8200, 1, 6, 10, 0]
  - [83, 1.0553415066864064e-64, 1.0553415066864064e-66, 1.0500515410101446e-65, 0, 8340, 1, 6, 10, 0]
  - [84, 2.6885068407509938e-107, 2.7213546579437803e-109, 2.6749000542293383e-108, 0, 8443, 1, 6, 10, 0]
  - [85, 4.65787477609389e-160, 4.657874776093891e-162, 4.6305992084729274e-161, 0, 8571, 1, 6, 10, 0]
  - [86, 6.650710766590756e-41, 6.650710766590756e-43, 6.617373660587536e-42, 0, 8682, 1, 6, 10, 0]
  - [87, 0, 0, 0, 0, 8700, 1, 6, 10, 0]
  - [88, 0, 0, 0, 0, 8800, 1, 6, 10, 0]
  - [89, 2.195841021353988e-137, 2.195841021353988e-139, 2.1848342301305773e-138, 0, 8902, 1, 6, 10, 0]
  - [90, 1.5688828751167006e-166, 1.5688828751167005e-168, 0, 0, 9057, 1, 6, 10, 0]
  - [91, 2.157149023346112e-207, 2.157149023346112e-209, 0, 0, 9165, 1, 6, 10, 0]
  - [92, 2.1612297043495524e-281, 2.1612297043495525e-283, 0, 0, 9276, 1, 6, 10, 0]
  - [93, 0, 0, 0, 0, 9300, 1, 6, 10, 0]
  - [94, 3.586342681497741e-279, 3.586342681497741e-281, 0, 0, 9450, 1, 6, 10, 0]
  - [95, 3.2799250483101995e-183, 3.2799250483101996e-185, 0, 0, 9526, 1, 6, 10, 0]
  - [96, 8.102222623232958e-136, 8.102222623232958e-138, 8.06160972275786e-137, 0, 9602, 1, 6, 10, 0]
  - [97, 4.775762440359585e-274, 4.775762440359585e-276, 0, 0, 9781, 1, 6, 10, 0]
  - [98, 1.0132761401164784e-118, 1.0132761401164784e-120, 1.0081970297357828e-119, 0, 9838, 1, 6, 10, 0]
  - [99, 2.0137365545805151e-72, 2.0137365545805152e-74, 2.0036425734499787e-73, 0, 9942, 1, 6, 10, 0]
# checksum fnv1a64 805f20a61f5ae9c7
