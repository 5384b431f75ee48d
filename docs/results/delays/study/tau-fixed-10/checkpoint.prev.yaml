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

rng: 577161396396652854 17371314569997965205 10035954954433003736 12545988189496437059 10872819190372803633 2415032299270034898 6130567860552402674 14807907980980333259 16769585620853326412 7606183571294031861 10167242603275906259 12618753646506419598 16051918663131224521 9824682270432000765 11892327983289933642 7544527916683384026 9701770194811642682 8433436254184215642 8111961590516924486 2498780049089042866 1695316305938919707 18070751575669753327 12523777189086566762 17811463354213495395 4040010505947291976 8388910630599239494 8595622574373710146 6326305729365465218 6284398209523173828 17504396685286356870 954711137450692689 14757258660218498467 490126980919533903 4349006681987715372 10388995384558183546 13474217884998200348 17312370017181504003 18445155908366299529 6906923054165819781 16458988164932784358 11189426865808071339 11853646721080055913 17682907272127242313 12840483529749469160 7981706465778926862 5904164089480824443 17531648937666548547 10739332646216278688 17405730548377027082 12137903862252646632 8167230285439715978 13501154395897955733 17699810405493991494 5513023279561091049 5476921398964220042 5216101087450249737 5334544231112844296 14740581949679449769 3989000907886981783 2916831867480524570 14316284278935064371 1935401304459251062 15692302241143163076 7397241700313683103 12928788459102873315 12511431710911394284 10199769286852975638 14123282685904773365 15048459136226073936 1030188028444881926 9329904791724493300 5234130550531199616 13516241042186803349 588891820715330473 12213581507382975807 13187452279643361137 2460623556880985752 2096349248210482253 13326639506469716551 14815887108577016054 2599561600023514581 10104762292784226270 14492811393028377289 14840900490917019002 3584393689127953460 12720450926841312439 15869232181789494860 7306061645836980856 11128623758652858138 2349752562961408659 12498215763905447729 13019734583779267679 7979657358952516427 17288617550293467592 8712823640139943395 379841530654906890 15333956233789817876 15859180945783485644 15307045232961750873 2799621600831334051 2744875844273206260 9923842082820653929 5282377332588413096 9223228873926958634 13779631964292875562 16848317575152287988 6950184571566458790 1565104465091917942 12330659750118813552 187776821355832511 18028883323180145883 12757875994185606725 7443679720091305262 7675788237544359387 4634089658390386566 7948878893585736782 15197890798571783992 10331665765853722662 8326271229998904217 2241388586441473783 162745219014129613 15506867056304207140 13945531558993651872 3268302471993428046 11330677714787391196 10357223660629360688 10572306463990303223 1536957115560815366 4634277017046589610 9707802597339278706 4213469568028088428 474857562408142230 7101554267694451973 13276915568538499866 8306913934520486200 2655600592798492219 3955486426137078584 11094526891663732591 13139117120575467283 1632320951765313182 10019638997936701557 17437150460998877829 15910171324501321446 527211205171370537 9908482613584733305 725039590350800103 12355258550950085772 6818311981940145326 8841232412465863035 54440721738673007 16689397466703611922 13203096008648233451 12275941083561025349 16198081380396555715 9188718776145144164 16764843052922405224 8122020649951225702 3514441938560715783 12537903347089262961 14230777865588907356 5997498655417666769 4528075174088124350 8046250194453786259 10895144431186907142 3889237739624379307 8240620543707898019 13414245596266374611 17430153542030611581 18277035019486313682 2243731688826295704 1170299813294439981 6806158160727627642 258605367003427316 2949412772997254413 12782247919724107420 1121186925864073338 14459113321870811650 11061903687477014673 17285691167824267149 1254327843091323870 13739737322831369457 17159279830219231294 7535176117893950656 10005166640216388687 8856220894465095996 13107087770288554786 5189429692477104337 6352539602535625165 10192382467262812858 7277422103123076457 1089312530461015191 3840157217095364273 5379994601727710010 1280418106604829151 4293199707459054184 13940615215836188746 7069332021052386131 14543514190248701011 18118373402980967422 15325157064847010594 9969725309569510536 1529176231048895835 11526595661475120553 17253800743966779146 7461325564677538639 2917168081125199851 10570212979965956043 11581107042052429922 15130520182382307021 14244231527908007041 2406078891104739535 17080709654187382728 3752836447223723953 7353414632999637223 11819054477534094444 10446700292748218822 16699044501074805969 15540332908490771553 2235876627872459061 3015059561899724971 10906810499666404513 18131579002622060656 3368336695880767200 14989007866051980346 13754997513483088866 15734205188353752798 10075504494873746699 16656443557728635481 2499369632966625675 7234551365894674630 886537240830016001 2136477188422949048 9390101403213756025 8194887858535243610 4013226754388367362 17079645911214066051 14366065934678588147 9157752337532321300 11667044261985728102 7139320421333495305 8799231080361339041 15017066905768445573 14838444553513362496 2420392924779367567 4144197045763640553 15789807835629996777 3010306733323649328 13982267718832114984 91974379344536140 13600067572914712285 11747554971879608077 12111317956270235047 11866581234058657675 6709422053845224382 9527314538339723411 14241953008594889361 10068897950399474680 1465920455896621911 1153748247428944978 11115315282023337797 2902456501757586752 13397457578948304871 6125718852745403305 12690600923451031601 11413337427608772793 4500779749740479586 8533157337821338777 5533294881776136401 13160248551620729955 8294610286579841652 17661484053468764619 18146092442482871081 14502911752535247966 17174512506297926797 3549146910287155038 13928585486070130093 9970100533775015011 4560013267892088496 5715352538026250461 6645556788212528835 11681485717198628798 17508087829888782368 3456074721533784592 12660967161082538702 9202068727201249334 1670358705588902462 1267712915776146899 16752859043244522409 18135867610350533507 16428916911076880226 4010836893081548651 8906036223058012374 15816159437633148616 14782513274367848855 814906658535102834 2098012965240057570 10019088900949208452 12300910424250395808 14860250240479258459 727731928547960982 1259542634519819562 3870737407538727792 13604964062021393143 11397719380168518361 5434830805037739847 9172652562700128091 10452957370529212802 16648204058690045511 497685775053918404 232520513303978323 16302315143239214978 16230560264275672563 60
next_genome_id: 10000
next_species_id: 157
threshold: 6
innovations:
  next_node: 16
  next_innovation: 34
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 14, 30], [0, 15, 32], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [1, 11, 24], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 13, 28], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 12, 26], [9, 6, 21], [10, 7, 23], [11, 8, 25], [12, 7, 27], [13, 7, 29], [14, 7, 31], [15, 8, 33]]
  splits: [[0, 7, 14], [0, 8, 15], [1, 6, 9], [1, 8, 11], [2, 7, 10], [3, 7, 13], [4, 7, 12]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7368859712040036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.108527513035698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47499764658820065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8113464232989891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7372155682875496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0204827496178015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0621180929525467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14693731925047443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26590611962516303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8485194744432494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0259647943253905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.025281184779556543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.034550761289683, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7368859712040036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.775504345430461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.108527513035698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44957293531212245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7146177884188073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7372155682875496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4180238504245477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0621180929525467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14693731925047443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1634059875432374, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5760195004205069, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0259647943253905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38807904560835443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06453595776895082, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1516574157157976, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.034550761289683, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4306938749899987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.108527513035698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47499764658820065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8076971688002067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7372155682875496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0057803574539799, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0800594612893775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14693731925047443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26590611962516303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8485194744432494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0259647943253905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.025281184779556543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.034550761289683, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3042567231342783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.108527513035698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47499764658820065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8113464232989891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0746041904447146, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0204827496178015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5374955199906895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14693731925047443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26590611962516303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2515420398596633, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8485194744432494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7083460066417828, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.025281184779556543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.034550761289683, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7368859712040036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0623157601807938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47499764658820065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.002482576566882444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2591436885808003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.971019144712776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9425208678550926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14693731925047443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3919127588671889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5284161303378971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6905887683559113, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0259647943253905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2574704136249915, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.025281184779556543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.845576519037618, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285943020237475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1038369936054595, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0623157601807938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4214492464615509, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.002482576566882444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2591436885808003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.971019144712776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0621180929525467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5254143193801548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3919127588671889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4467979208904279, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8485194744432494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7083460066417828, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7088696977265448, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.025281184779556543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.845576519037618, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6357428078920295, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.108527513035698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22191257480456983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8012589034180438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09282323948133298, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0204827496178015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0811338857391073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45887104978187154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15799877084948621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8485194744432494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5864924043871578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3351422564326283, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10304848056137228, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3732321791288833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.034550761289683, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7368859712040036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8692394337991964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.108527513035698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0982964432118919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8113464232989891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7372155682875496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0204827496178015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0621180929525467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5254143193801548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4169842239073013, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8485194744432494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5345248178630624, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0775884170700436, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.181803576051606, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285943020237475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.07136412499982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6695215927090667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09317202242094023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.574750614958296, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6043732440262874, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.971019144712776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0621180929525467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5254143193801548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3919127588671889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7532337316591307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7083460066417828, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3252711356683458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8087663404458891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.32008086787107, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285943020237475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.108527513035698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6695215927090667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.002482576566882444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2591436885808003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3309046235176485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2415302623973652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5254143193801548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3919127588671889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8485194744432494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.571782114641276, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7083460066417828, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.47451712684164654, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.025281184779556543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.034550761289683, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285943020237475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0623157601807938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6695215927090667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.002482576566882444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2591436885808003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.971019144712776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0696067089505576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5254143193801548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3919127588671889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5041924325074907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49865000892930933, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7083460066417828, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.387207205173394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.845576519037618, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285943020237475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7495371825795607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9637826137524057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20872944507982405, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2591436885808003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.627773749943187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0621180929525467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10439333916084231, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3919127588671889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.33730905977718, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7083460066417828, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14956411536170122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.845576519037618, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7368859712040036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.108527513035698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32415804699304407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8113464232989891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3535163098220888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.832320045393641, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9001428135259137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14693731925047443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26590611962516303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8485194744432494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0259647943253905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.025281184779556543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5302516446584766, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2064528245848167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4455019850428545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47499764658820065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0292880594745104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7372155682875496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7143679620846801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26590611962516303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9065945769266187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.329194686002245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0852569246560284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8638553335278776, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3872250389555871, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.025281184779556543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7876068226028372, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7368859712040036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.108527513035698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06751912856041897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8113464232989891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7372155682875496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7519489142806481, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0621180929525467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14693731925047443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26590611962516303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8485194744432494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4462615586729177, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0259647943253905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7807579951967932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0951032623179158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.025281184779556543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.034550761289683, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6887014402665967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.198691415210404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9146293526984468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5933450793035735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7986199870096735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5617476133556423, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.052541717234076885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2203617060534127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7735682765043688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.473967051990585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6975825056431119, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3159148675198193, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.15907594201198, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4428650870232684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0204863193043714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6887014402665967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17343693150244927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.169484671869089, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9146293526984468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5933450793035735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5522652453635484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40827462331302944, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1902245994779823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5216822371302317, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.435973227725232, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.201708293148723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7400848548367558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4746651431355049, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6822904059812843, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.15907594201198, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13105842136260026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14425500670476107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2417531840789293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.07811710796382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40827462331302944, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9628853471923199, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8044819275095494, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21195304308054297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.201708293148723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8734901163158532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0213197293305707, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7645005478616445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.845654842436728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.181012239070121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.169484671869089, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1607609639885799, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.209709238377608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7227893479904806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05859079036077791, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8103597952892281, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2021497369120242, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.45876406106427514, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.291340506886531, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8265891923257245, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.827157428407043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8824518726911939, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.15907594201198, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4072208631585668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06911032255023142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4805352903244884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1607609639885799, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.209709238377608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.471076050880893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40827462331302944, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1152261893170838, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4988514977740173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.201708293148723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7400848548367558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.02947353937215713, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.570305476773501, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.15907594201198, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06655709521191105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.269069587235647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5191635817788134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6323774223832375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5242905664973083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40827462331302944, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4391370086288267, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19304826751617982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.201708293148723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.013796497668566832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7118823476671645, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5057006296195219, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14425500670476107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4117557502967197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.07811710796382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40827462331302944, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29419045229350393, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5025962616883297, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21195304308054297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.201708293148723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8734901163158532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8002601563604118, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3643312350185295, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.269069587235647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012256631504049098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.529175673420207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5242905664973083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1717438594776317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0303292791688565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.19979125663796582, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.201708293148723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5873337747663574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7118823476671645, enabled: true}
  - id: 9923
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.102384643959905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012256631504049098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5933450793035735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5242905664973083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30625013812985175, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9628853471923199, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4988514977740173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.473967051990585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5873337747663574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3159148675198193, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7118823476671645, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5337168186136787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.181012239070121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.169484671869089, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1607609639885799, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.209709238377608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.843381528782086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05859079036077791, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8103597952892281, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.1412883721827662, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.364671542844075, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4988514977740173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.291340506886531, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8265891923257245, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9062176403106524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.941942383214302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.15907594201198, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.461627580558003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.076239339811941, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43481385667128947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7816237394070176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5242905664973083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40827462331302944, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9628853471923199, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4988514977740173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.9700565337726226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9996078574741873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7118823476671645, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8549205026044921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.181012239070121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8822211144633085, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6499924572981209, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1607609639885799, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.209709238377608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.3493057977305756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05859079036077791, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8103597952892281, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2755733776679645, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4988514977740173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.291340506886531, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8265891923257245, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.941942383214302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.15907594201198, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8687375158398747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7320012534057696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3229736464640687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7816237394070176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5242905664973083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.22439107279624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9628853471923199, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10759086707271973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07370874459955484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8020853120943703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5873337747663574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29308596764443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7118823476671645, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.614149025704279, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1936945725161854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6887014402665967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.388617063222519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.169484671869089, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9146293526984468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5933450793035735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.3963988424706884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4315939567691151, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.052541717234076885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4562380908872974, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5216822371302317, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4988514977740173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.201708293148723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7400848548367558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6561715545563853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2451549183223158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.15907594201198, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4232159900378663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09299795846901149, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9539598408175076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.198691415210404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012256631504049098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3575245479289832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33447367928431726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5617476133556423, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9628853471923199, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.504791502287255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0046259638286643145, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1156107754343285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.473967051990585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17605497166079698, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1544013589580986, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9199081971771222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3159148675198193, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.353294653093285, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6887014402665967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6805506669729382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9146293526984468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5933450793035735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5522652453635484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0556035552035512, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.052541717234076885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0909836633014591, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4988514977740173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.473967051990585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7400848548367558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27702567708406156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1757443817103463, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3159148675198193, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.15907594201198, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8549205026044921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4003248891467757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2189804038658231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.169484671869089, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1607609639885799, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.209709238377608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7227893479904806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5238090041457835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2128568289324807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.663358042947825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4988514977740173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.291340506886531, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8265891923257245, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.941942383214302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.15907594201198, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1936945725161854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.778301912599601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.169484671869089, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4198120767706948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7717734061353899, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.082504323987052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14266118099776548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30365139305382294, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1003718291279614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0854500168448715, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4988514977740173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.787413923526286, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7400848548367558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.051936264996088166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3159148675198193, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.15907594201198, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7472815924257694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8765722270844214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5376992242737535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39176252997764527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.269069587235647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05152579132096034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7816237394070176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5242905664973083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19333165262743277, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7702056283444553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8712176545197645, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4988514977740173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.142857668756043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5873337747663574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11354240216415257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7118823476671645, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.042503232039681704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0246850963804837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9292335129818101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8697726612238683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.833628440051779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25705951932305093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4114756900066077, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.061977474894676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3350077603924999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30170357205991205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1710351884982535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0246850963804837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47727640307002595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9292335129818101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9065945769266187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.995975885976976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0852569246560284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9774446214464363, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.061977474894676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4100039483585947, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12017647683340082, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.832414355303277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12642712030279762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4187930488943168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.042503232039681704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0246850963804837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9292335129818101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19024250199801696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.308398215978592, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7066009222773357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25705951932305093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6958188905124336, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7134309095891471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3350077603924999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1476101011052102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9285435213415558, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9292335129818101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8697726612238683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.833628440051779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9130858913972408, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5539947598101875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.061977474894676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.16674004356766334, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037153210603491, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1870756757826966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.042503232039681704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0246850963804837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5160439756034503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9065945769266187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1564561753093482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8944646404610082, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.995975885976976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0852569246560284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6958188905124336, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4573787806866867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5389313260178799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12017647683340082, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47233967580459735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1710351884982535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14886236134210581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0246850963804837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9292335129818101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1732749961024456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.6840099943237408, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2361023683495691, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9774446214464363, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.061977474894676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4067193629910718, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12017647683340082, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2969360600137607, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46556557565929235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18726301599281814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9855920070619255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9292335129818101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9065945769266187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.207068702085893, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.995975885976976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7305800903399696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9774446214464363, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.061977474894676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.021477562698272057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7221753028472757, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4801481239122257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9686687060883694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.555265464591773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.005646760156271746, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18389576353709114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5154895800652197, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6517038266101651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0225554283925398, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2155812642359, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.956619927411069, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.08779599414896, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0972791978424712, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3350077603924999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3396271669625137, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0014496887055853724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3403573250327101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3434890751262135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5374257150068424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9292335129818101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8697726612238683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.833628440051779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25705951932305093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4114756900066077, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.061977474894676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.893803654248501, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5071042999226956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0246850963804837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9292335129818101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.056482426382534, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3462658257131175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9157858267260037, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.143539086367915, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9774446214464363, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6392695911023556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3350077603924999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7221753028472757, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6238613565511142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.251597321334612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5160439756034503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19024250199801696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38528682612001675, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.308398215978592, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7066009222773357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25705951932305093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2304476256020576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9850198301984754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3350077603924999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7696766384475201, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9653751945267761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3140180990626833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.498085668847028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03346548437914949, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0246850963804837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5160439756034503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19024250199801696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4954082354825818, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.308398215978592, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7066009222773357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3844142839890981, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6958188905124336, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4573787806866867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3350077603924999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0116754428345374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11798218228794169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5071042999226956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0246850963804837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9494343512110192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9065945769266187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6955296411779928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.967482887001028, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.120540269165145, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0852569246560284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.467934787812883, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6364076506684679, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5389313260178799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12017647683340082, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3357428355789136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0992647209062818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.666871448557101, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5160439756034503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.699215044441439, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38528682612001675, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.308398215978592, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7066009222773357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07611024007750372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2018157269567253, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4573787806866867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3350077603924999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8290472265475646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.042503232039681704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2627432761767328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0246850963804837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5160439756034503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19024250199801696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08212178665627312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.68875987194723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15141387642926146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6958188905124336, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4398733597609772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09363983742473392, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08513420853953663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0246850963804837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5338484653091369, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8697726612238683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38528682612001675, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6961591677972574, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25705951932305093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4114756900066077, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4573787806866867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3350077603924999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0492426392883458, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2631617533761337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07864835954650284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.042503232039681704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0246850963804837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.293511450046244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7565867184022453, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.035174719042219804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38528682612001675, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.308398215978592, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.345767122149135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25705951932305093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6958188905124336, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4573787806866867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3350077603924999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8834386310037623, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30170357205991205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1710351884982535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5363739991479906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9292335129818101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9065945769266187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.995975885976976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0852569246560284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9774446214464363, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.061977474894676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9963184545740111, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12017647683340082, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.367215174808775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12916958567128267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5071042999226956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0246850963804837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9494343512110192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9065945769266187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3462658257131175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9157858267260037, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0852569246560284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9774446214464363, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.352316735840233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5389313260178799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12017647683340082, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2441182551419683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.425616601511273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16688885830342054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4685764024958057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.042503232039681704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0246850963804837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3351733347193389, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19024250199801696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3462658257131175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9570552825752334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25705951932305093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3119784401198529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6392695911023556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03135573630441246, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7855487594092938, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4024169860374176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5009846095259951, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5071042999226956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0611864197005985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220947286295496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9494343512110192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9065945769266187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3462658257131175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9157858267260037, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4171797314050996, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9774446214464363, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6392695911023556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10598392735615902, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7221753028472757, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.261856407942468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759189049436868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6014671906213984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11697333856979064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4746969575099965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7174294143658715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4783163390422689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935655918606479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9237184672725278, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.819441165694484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3820990627436056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5004255734176033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20294302396367953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3874134253912187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3573648504807045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6353707651961663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4239817118271823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.245731103290466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.334489195909618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37544717387015236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7939660299381894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.843130055184061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.818358168081541, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9727444450820624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7646358501599476, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0728729587085475, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.454707216458987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3874134253912187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8661188481289162, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10906358992160459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9858510829872069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.245731103290466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20323920991843397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.949158312729111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7939660299381894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8860265151410707, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.623723267764364, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.7591763186907805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.036242825813185, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.818358168081541, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9727444450820624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11497516361810955, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9712382368276627, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.502002984935572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8686360805783759, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6744715304059992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6854890281178913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36851221233104914, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4490393871930207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5734799150291361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20969536847884726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35433173811474905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5108655450798163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.439481925321717, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7942095683224443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.454707216458987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0778767125742175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6014671906213984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6353707651961663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4239817118271823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8154815831095266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.579000733506692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37544717387015236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2509872190352191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09747321153690625, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.818358168081541, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9727444450820624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6856444385811935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3740445737879006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3874134253912187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3573648504807045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6353707651961663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7792278738672465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.768257341991539, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5734799150291361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7354974403466156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5838892333343935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40639910654619493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.843130055184061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.818358168081541, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9727444450820624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6856444385811935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0728729587085475, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.502002984935572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2871368666568404, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8050797453874816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1351074409546672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30533329852374597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4490393871930207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.695319446829753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2675545405244457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7011548184431728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5372112699053759, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6643909732022083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.938377033101828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2993164803284589, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7942095683224443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41100284835257517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759189049436868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6014671906213984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11697333856979064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4239817118271823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.245731103290466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.992106552047768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7939660299381894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4184827804803822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7000833915427211, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.843130055184061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14656497809204183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.819441165694484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9727444450820624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5004255734176033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.3534388697731115, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22683585777851323, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.454707216458987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3874134253912187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3826208238595508, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6353707651961663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4239817118271823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.245731103290466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1472610349712848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37544717387015236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.633947217678626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3988987026580541, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.843130055184061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4368971504725305, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.818358168081541, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.68953761740324, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9727444450820624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5870633231695696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.094341408904573, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1590609695783003, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1694036000066096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3874134253912187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6014671906213984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5673793228336226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4746969575099965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7174294143658715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6992215203313448, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37544717387015236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935655918606479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1123294438141615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.843130055184061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5694212508371154, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.818358168081541, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9727444450820624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8021468340376646, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0728729587085475, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6819374098309721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3874134253912187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3573648504807045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1351074409546672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4873818575047466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.245731103290466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2319722830826232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.695319446829753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.237453222081066, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3914333043794977, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5430411797907517, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6179688380257106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.938377033101828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2993164803284589, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05550998857994449, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.502002984935572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2871368666568404, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6786699187133515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1351074409546672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30533329852374597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4490393871930207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335345597032233, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.695319446829753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2675545405244457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3914333043794977, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18982634976452978, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3056015233845892, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6179688380257106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.938377033101828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2993164803284589, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.740392884931823, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.848146191647102, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.454707216458987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4997344787368113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3573648504807045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6353707651961663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4239817118271823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.245731103290466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5734799150291361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7614506545197237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7939660299381894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7924254657512599, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2592534064961465, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.843130055184061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.818358168081541, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3666439540378823, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9727444450820624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6856444385811935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0728729587085475, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1435282835091232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759189049436868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0936569916313497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11697333856979064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.992818932516278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7174294143658715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4783163390422689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935655918606479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.21150208865425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9237184672725278, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.34330250484409, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3820990627436056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5376422953224753, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.196758844340295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03634388795261717, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.261856407942468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8656170246689034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8050797453874816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11697333856979064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30533329852374597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4490393871930207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6188149697687846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.695319446829753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935655918606479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.819441165694484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2993164803284589, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7942095683224443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.065951257305586, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2449954067330061, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.261856407942468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759189049436868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6014671906213984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11697333856979064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4746969575099965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7174294143658715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04179650605357765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935655918606479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6635991297137773, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.224001351726893, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.966936297597859, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7638680238027327, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.819441165694484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3820990627436056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2701703954667136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6772161135464483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8906523767114869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6503845793749292, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11697333856979064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4746969575099965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7174294143658715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5235814531634619, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4783163390422689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935655918606479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9237184672725278, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43077198518845194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.967894924202317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33405062869155483, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5004255734176033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6103441535993572, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.502002984935572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5923242479244517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34114731122000386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4620368369527607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30533329852374597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4490393871930207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.103753667371699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2675545405244457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3914333043794977, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6256067369804201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11381171189564898, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.938377033101828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2993164803284589, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7942095683224443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19843840078199582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3874134253912187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8425693399111296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1351074409546672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4239817118271823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.245731103290466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5734799150291361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37544717387015236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7939660299381894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.843130055184061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9942938492301443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.938377033101828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0115018387409855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9727444450820624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6856444385811935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2980744910204112, enabled: true}
  - id: 9974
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3149746285916763, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3874134253912187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3573648504807045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0413408909804005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4239817118271823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.245731103290466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2083183749657778, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6345222641024942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7939660299381894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8982622526852575, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11102210102637661, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.818358168081541, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6700669188813944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9727444450820624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6856444385811935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0728729587085475, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.502002984935572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2871368666568404, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8050797453874816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11474786461808278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30533329852374597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5002786587538419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.695319446829753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9373069187567461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3590935413284961, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4534315783289824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1530827514695952, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6179688380257106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.938377033101828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2993164803284589, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3919175722033801, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.021532151616998, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6221403415745148, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9124387984609552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2871368666568404, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8050797453874816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1351074409546672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30533329852374597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.627890039707911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.695319446829753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2675545405244457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4469306891585734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6179688380257106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.358883255763223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1960186515524318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7942095683224443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8253694990852245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5131201777272132, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3573648504807045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6353707651961663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4239817118271823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4490393871930207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5734799150291361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10420116558474812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15733551818252145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3914333043794977, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6179688380257106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.818358168081541, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.244570172961155, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4801337883407336, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6856444385811935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.502002984935572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3808023922796058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8050797453874816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1351074409546672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30533329852374597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4490393871930207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5542029683760604, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2675545405244457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3914333043794977, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6179688380257106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.938377033101828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2993164803284589, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7942095683224443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3962383087812207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759189049436868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6014671906213984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016124836793801903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.903429319257431, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7174294143658715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4783163390422689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935655918606479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9237184672725278, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.819441165694484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3820990627436056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7656355808907073, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6010266796464943, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06518523858070224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2871368666568404, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6014671906213984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1351074409546672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30533329852374597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2890965826444314, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.695319446829753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.775799108987112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2181435492934964, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3820990627436056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7942095683224443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.046449061762945054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3874134253912187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3573648504807045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6353707651961663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4239817118271823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.245731103290466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5734799150291361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14871100207793908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7939660299381894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19401565711979613, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.843130055184061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.818358168081541, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9727444450820624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6856444385811935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.68030822631485, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0728729587085475, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.502002984935572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3874134253912187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3573648504807045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2578737244818119, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4239817118271823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.940136046112247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3956810952740313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.695319446829753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2675545405244457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526971668675478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.49274912074067556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.843130055184061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6179688380257106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0559240980618463, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.370927084160522, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9727444450820624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7942095683224443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0728729587085475, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.454707216458987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3874134253912187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6014671906213984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11697333856979064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4239817118271823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.223993459970732, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2778102920767026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4783163390422689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8872246192617057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1035789675297844, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2351227480790679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.255759035233367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.3407331181955424, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3820990627436056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6856444385811935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.261856407942468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4970039000841415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.425117404826204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3015996427635992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4746969575099965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7174294143658715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4783163390422689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935655918606479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.251315642837074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.019063880217207, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23694096929419545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.819441165694484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3091701546242787, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35724791832932984, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8497741755639923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.261856407942468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.569627241276817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8050797453874816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11697333856979064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04203199166900018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4490393871930207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.160023403313696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935655918606479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3914333043794977, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6179688380257106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7737748284671102, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9813205138951144, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5004255734176033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4035350871915089, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.261856407942468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759189049436868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6014671906213984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11697333856979064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4746969575099965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7174294143658715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1638910122904218, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9725160672521314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935655918606479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5382392186238351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.8817278657446215, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9237184672725278, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.819441165694484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27088043973146203, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.133015974577823, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937164925286185, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2422732402792511, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1701570712800606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759189049436868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7875730996311333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38798029125491407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4746969575099965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7174294143658715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4783163390422689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935655918606479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9237184672725278, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8147312957745723, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.819441165694484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.74274525791259, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3820990627436056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5004255734176033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.164033297812701, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3781969535777649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3874134253912187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6087633763429054, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.019662224691797348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22721591112292994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.245731103290466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3100438019239278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37544717387015236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7939660299381894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4299147023089729, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5018087848336017, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8581770788248744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.938377033101828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6322548647726509, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3281999967833478, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.536919910873306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2693286164413906, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9509537954718292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759189049436868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9222049076868065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.485660890658316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30533329852374597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7174294143658715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4783163390422689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935655918606479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5635610887812952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5566127245259502, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.938377033101828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7096226878247478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7942095683224443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5581482123728363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.454707216458987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3874134253912187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3573648504807045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6353707651961663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4239817118271823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.245731103290466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5734799150291361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9221437660729137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7939660299381894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.843130055184061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.3740514354089566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12971147848729614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9727444450820624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.30580644534548485, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0728729587085475, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.454707216458987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2871368666568404, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5272240243030272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6353707651961663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4239817118271823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.245731103290466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5734799150291361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37544717387015236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9051974666272986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6179688380257106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8935257983724543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.157229118753712, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9727444450820624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6856444385811935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0728729587085475, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.454707216458987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3874134253912187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.676720723871609, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6353707651961663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7475004493480613, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.39799556269347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5734799150291361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37544717387015236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7939660299381894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.843130055184061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.299927078076484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9727444450820624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6856444385811935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0728729587085475, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.261856407942468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0427989893883625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6014671906213984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6353707651961663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4239817118271823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7174294143658715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15446838674245966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7939660299381894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.342391457213837, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3269857404419545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.99572437257956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3820990627436056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5004255734176033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0728729587085475, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7807915373286822, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759189049436868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6014671906213984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11697333856979064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4746969575099965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7174294143658715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6510590225602835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6906631897853699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935655918606479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5040810986265337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9237184672725278, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.819441165694484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2554960246148927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5004255734176033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13351749668288904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759189049436868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0519131217804207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.049983209020981745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4746969575099965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4490393871930207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3496407520932985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4783163390422689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935655918606479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.819441165694484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6573053708223293, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2993164803284589, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5004255734176033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6678133238992823, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5493625358103316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759189049436868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0846633232041537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24781538820785604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4746969575099965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4490393871930207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10195899957672344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2675545405244457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3914333043794977, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9237184672725278, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6179688380257106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.819441165694484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.178737911115678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2993164803284589, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.93026717696604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.752961781392404, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07719831803164062, enabled: true}
  - id: 9997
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1388211617846677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759189049436868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3573648504807045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11697333856979064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4746969575099965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.245731103290466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4067976167926618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8935055128515252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.072482951123171, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6941167333749483, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.843130055184061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.293289114201127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3982269216365635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.807856467433632, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8461604490083867, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3820990627436056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6856444385811935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0728729587085475, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.261856407942468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759189049436868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6014671906213984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17457373751046432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4746969575099965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.188777027983744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1570896237877204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4783163390422689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935655918606479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38322502135356046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9237184672725278, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9245640218337282, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.819441165694484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.381332470242276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3820990627436056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5004255734176033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0928232665086006, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0345628830715734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2489204800833902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8050797453874816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2082087717601664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30533329852374597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4490393871930207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3130529082002915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.695319446829753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.117317664221739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3914333043794977, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4236879252868796, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6179688380257106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.938377033101828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2993164803284589, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7942095683224443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41681672559263894, enabled: true}
species:
  - id: 68
    best_fitness: 10
    last_improved: 81
    created: 54
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914]
    representative:
      id: 9800
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7368859712040036, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.6748109965576996, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.108527513035698, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.47499764658820065, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.2022543070217127, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8113464232989891, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7372155682875496, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0204827496178015, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0621180929525467, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.14693731925047443, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.26590611962516303, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.5766001788152977, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2421698526618199, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8485194744432494, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.7297906406306773, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.0259647943253905, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.4131408471839921, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9163220389841473, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.025281184779556543, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.034550761289683, enabled: true}
  - id: 128
    best_fitness: 10
    last_improved: 96
    created: 80
    members: [9956, 9963, 9964, 9974, 9981, 9990, 9991, 9992]
    representative:
      id: 9816
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.08707686979188672, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.7759189049436868, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.0917910193260996, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5451746802423059, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.30533329852374597, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.245731103290466, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5183582077494119, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.28112153562510134, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.176611519603573, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.1809463670276808, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9241727261899979, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.02808334621326, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.3240595070586467, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.938377033101828, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2632798447864926, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.0652226312601556, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.3969364893825555, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.7927803946088021, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -4.955339721345634, enabled: true}
  - id: 133
    best_fitness: 10
    last_improved: 95
    created: 85
    members: [9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933]
    representative:
      id: 9846
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.0017449015387734, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.216412925651669, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.1991400524976565, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.8696219941563728, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.14136163549677538, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.169484671869089, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.012256631504049098, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.8430944029898224, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.5242905664973083, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.40827462331302944, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9628853471923199, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.948826504588441, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.25248831651053893, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.4988514977740173, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 4.482514134511434, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8265891923257245, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7086138593751381, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6339991038401721, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.857486282308384, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.004074127130703, enabled: true}
  - id: 140
    best_fitness: 9.013567638048606
    last_improved: 96
    created: 89
    members: [9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954]
    representative:
      id: 9898
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.5676837500637442, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.246399678233471, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.381181587331274, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.11798218228794169, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5616654004377268, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.8276023951159885, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5824933031302122, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.15677464308675892, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0246850963804837, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.62821268458266, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9292335129818101, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9065945769266187, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9869482224136203, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.573597197198778, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.9157858267260037, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.9172970012253643, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9774446214464363, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.061977474894676, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8006226977353041, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7221753028472757, enabled: true}
  - id: 151
    best_fitness: 10
    last_improved: 97
    created: 96
    members: [9955, 9957, 9958, 9959, 9960, 9961, 9962, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9975, 9976, 9977, 9978, 9979, 9980, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9871
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.454707216458987, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.2049988527478597, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.436126301510569, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.1351074409546672, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.05641033448707361, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.471003360404845, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.249138690942588, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.695319446829753, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.955984899192051, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8777143247172277, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5360091411413143, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.997569468671219, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.64327948602909, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.0066878281105108295, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.938377033101828, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.7246523359328827, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6710278784149402, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.5005463317081094, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.460438859730359, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9401888087306222, enabled: true}
champion:
  fitness: 10
  generation: 28
  genome:
    id: 2851
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1809548514784387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8714743314628738, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2547730493823865, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3885259574135684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47463519611161, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.048242927319197, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3782640363564663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3775221384872387, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4752727913178938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11012943055646435, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40570386762368066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19724117571742758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.752267941550148, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9013626195638382, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.548801179789763, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0925020850123113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.2093687480686683, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.560946790319107, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6157032314606297, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12943263234307498, enabled: true}
history:
  - [0, 3.0415918442928525, 0.034382502730005725, 0.30359519486567205, 0, 45, 4, 6, 20, 0]
  - [1, 3.0415918442928525, 0.05902375116043182, 0.3825156160824869, 0, 100, 4, 6, 20, 0]
  - [2, 3.0415918442928525, 0.07617030966581774, 0.389147532918215, 0, 200, 5, 6, 20, 0]
  - [3, 3.0415918442928525, 0.08063208599597906, 0.3521031004421522, 0, 300, 4, 6, 20, 0]
  - [4, 3.0415918442928525, 0.09903619536943159, 0.40627332315405235, 0, 400, 2, 6, 20, 0]
  - [5, 3.0415918442928525, 0.10172408164453482, 0.39082366684534514, 0, 500, 1, 6, 20, 0]
  - [6, 3.0415918442928525, 0.1085710381408106, 0.37235554394083303, 0, 600, 2, 6, 20, 0]
  - [7, 4.789738749199363, 0.1726147337851388, 0.6551695406217523, 0, 781, 3, 6, 20, 0]
  - [8, 4.789738749199363, 0.2536569716662255, 0.7603913749066399, 0, 800, 1, 6, 20, 0]
  - [9, 4.789738749199363, 0.26182124590981193, 0.8388349377967765, 0, 900, 2, 6, 20, 0]
  - [10, 4.789738749199363, 0.2505749277751337, 0.7800073044297373, 0, 1000, 2, 6, 20.01, 0.01]
  - [11, 5.7250900570922525, 0.45768785191139566, 1.2520406636684454, 0, 1112, 2, 6, 20, 0]
  - [12, 5.7250900570922525, 0.37668019062598723, 1.0760208879022377, 0, 1257, 2, 6, 20, 0]
  - [13, 5.743138161411645, 0.38162764713203573, 1.1504779905939455, 0, 1310, 3, 6, 20, 0]
  - [14, 8.019519474580177, 0.46749530224430613, 1.3316096837702593, 0, 1425, 3, 6, 20.01, 0.01]
  - [15, 8.019519474580177, 0.36132514125240534, 1.020528574914265, 0, 1500, 6, 6, 20.01, 0.01]
  - [16, 8.019519474580177, 0.6170621540208796, 1.5522733963594748, 0, 1600, 3, 6, 19.99, 0]
  - [17, 8.019519474580177, 0.5091005464356302, 1.3912115204064328, 0, 1700, 4, 6, 20, 0]
  - [18, 8.019519474580177, 1.1861752207896759, 1.9452813089536827, 0, 1800, 4, 6, 20, 0]
  - [19, 8.543453026948514, 0.8979623995197217, 1.9357462694403806, 0, 1978, 5, 6, 20, 0]
  - [20, 8.543453026948514, 0.6980367738786328, 1.604253191538121, 0, 2000, 7, 6, 20, 0]
  - [21, 8.543453026948514, 0.7576314536579918, 1.7176410933018513, 0, 2163, 5, 6, 20.01, 0.01]
  - [22, 8.543453026948514, 0.6712664980347616, 1.7147794891402324, 0, 2200, 5, 6, 19.99, 0.01]
  - [23, 8.543453026948514, 0.9565078684527458, 1.8509926862366752, 0, 2363, 5, 6, 20, 0]
  - [24, 9.7596844829551, 0.9988042183033147, 2.084190353935539, 0, 2437, 5, 6, 20, 0]
  - [25, 9.7596844829551, 1.249995349453174, 2.4347920895366664, 0, 2563, 4, 6, 20, 0]
  - [26, 9.773683679921412, 1.4540988744483463, 2.655416011340004, 0, 2647, 4, 6, 20, 0]
  - [27, 9.773683679921412, 1.2639779603039987, 2.440881659738366, 0, 2732, 5, 6, 20, 0]
  - [28, 10, 1.3399659586763644, 2.336658820761522, 0, 2851, 6, 6, 20, 0]
  - [29, 10, 1.4085248138636481, 2.3487360198940075, 0, 2957, 7, 6, 20, 0]
  - [30, 10, 0.9651417013074195, 2.343295559651186, 0, 3072, 5, 6, 20, 0]
  - [31, 10, 0.9373786692424951, 2.0153372402605467, 0, 3161, 6, 6, 20, 0]
  - [32, 10, 1.1278748517716761, 2.456329558964693, 0, 3262, 8, 6, 20, 0]
  - [33, 10, 0.9399687203103774, 2.1096846902334097, 0, 3329, 5, 6, 20, 0]
  - [34, 10, 0.8378304685775155, 2.4197880358355843, 0, 3409, 7, 6, 20, 0]
  - [35, 10, 1.0638636753560293, 2.7293293520706268, 0, 3509, 6, 6, 20, 0]
  - [36, 10, 0.7569431041573211, 2.1619901839583644, 0, 3623, 4, 6, 20, 0]
  - [37, 10, 1.3005098105065553, 2.8685083282510475, 0, 3720, 4, 6, 20, 0]
  - [38, 10, 1.851024125300903, 3.358447756564043, 0, 3840, 7, 6, 20, 0]
  - [39, 10, 1.512700639215533, 3.21046916421707, 0, 3918, 4, 6, 20, 0]
  - [40, 10, 1.2953621447919712, 2.789217891028335, 0, 4027, 7, 6, 20, 0]
  - [41, 10, 1.0831594746792959, 2.5793901786938895, 0, 4111, 7, 6, 20, 0]
  - [42, 10, 0.746371581047899, 2.067307974436657, 0, 4236, 7, 6, 20, 0]
  - [43, 10, 0.7173439497235915, 1.9050997638700515, 0, 4327, 8, 6, 20, 0]
  - [44, 10, 1.2168392805714219, 2.4441504487129664, 0, 4410, 6, 6, 20, 0]
  - [45, 10, 1.8009989056341067, 3.1611309316815097, 0, 4518, 9, 6, 20, 0]
  - [46, 10, 1.7002187958928192, 3.3358195685595553, 0, 4605, 5, 6, 20, 0]
  - [47, 10, 1.2168196582304138, 2.882067975488815, 0, 4700, 5, 6, 20, 0]
  - [48, 10, 1.6630765754010328, 3.351412450364989, 0, 4800, 4, 6, 20, 0]
  - [49, 10, 1.3703682032631483, 3.0756036691755284, 0, 4900, 4, 6, 20, 0]
  - [50, 10, 1.500228822384559, 3.2188581876348223, 0, 5000, 7, 6, 20, 0]
  - [51, 10, 1.5795608785431576, 3.0108218781948737, 0, 5100, 4, 6, 20.01, 0.01]
  - [52, 10, 0.8356263483465172, 2.2599562122751844, 0, 5200, 6, 6, 20, 0]
  - [53, 10, 1.086973305867329, 2.4519378237641822, 0, 5300, 5, 6, 20, 0]
  - [54, 10, 0.9083858283937346, 2.2409860680778118, 0, 5400, 5, 6, 20, 0]
  - [55, 10, 1.4309288600270405, 2.9761353134992294, 0, 5500, 4, 6, 20, 0]
  - [56, 10, 0.9722993726846036, 2.2090834630531737, 0, 5600, 4, 6, 20, 0]
  - [57, 10, 0.7725474933360766, 2.0215273166626204, 0, 5700, 5, 6, 20, 0]
  - [58, 10, 1.278205337555623, 2.7996246790233905, 0, 5800, 7, 6, 20, 0]
  - [59, 10, 1.1166174208161073, 2.5320035556969827, 0, 5900, 4, 6, 20, 0]
  - [60, 10, 1.255452254086224, 2.597157412298738, 0, 6000, 5, 6, 20, 0]
  - [61, 10, 0.9848877469380352, 2.4127804955155354, 0, 6100, 5, 6, 20, 0]
  - [62, 10, 0.9788023614209749, 2.2536829502409272, 0, 6200, 8, 6, 20, 0]
  - [63, 10, 0.9183984356532986, 2.330311998540601, 0, 6300, 7, 6, 20, 0]
  - [64, 10, 0.7591759606579884, 1.741254907271106, 0, 6400, 5, 6, 20, 0]
  - [65, 10, 0.71348773038424, 1.7457801313320607, 0, 6500, 6, 6, 20, 0]
  - [66, 10, 0.7326794777334699, 1.8935624609103938, 0, 6600, 4, 6, 20, 0]
  - [67, 10, 0.5684963695194307, 1.7389665985245666, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 0.7187249520324893, 1.9552995028420512, 0, 6800, 11, 6, 20, 0]
  - [69, 10, 0.970758848535015, 2.2272044645598106, 0, 6900, 16, 6, 20, 0]
  - [70, 10, 1.162835321111922, 2.4541099099060095, 0, 7040, 12, 6, 20, 0]
  - [71, 10, 1.034099594622209, 2.3164728297016692, 0, 7117, 9, 6, 20.01, 0.01]
  - [72, 10, 0.915795857872462, 2.1289115311025313, 0, 7242, 6, 6, 20, 0]
  - [73, 10, 1.153868377833451, 2.5396783512252536, 0, 7339, 7, 6, 20, 0]
  - [74, 10, 1.1302380778916152, 2.471315969990554, 0, 7450, 7, 6, 20, 0]
  - [75, 10, 0.9321789061649899, 2.300575295130982, 0, 7528, 6, 6, 20, 0]
  - [76, 10, 0.7250820621417319, 1.9803417681075424, 0, 7647, 11, 6, 20.01, 0.01]
  - [77, 10, 1.1028953914910415, 2.3450719366869723, 0, 7707, 10, 6, 20, 0]
  - [78, 10, 1.103563271937995, 2.4368124495894348, 0, 7838, 10, 6, 20, 0]
  - [79, 10, 1.4874985651992174, 3.160073013739867, 0, 7938, 8, 6, 20, 0]
  - [80, 10, 1.5181078679487607, 2.9745807848974657, 0, 8021, 12, 6, 20, 0]
  - [81, 10, 1.9171719389672208, 3.1715836336077077, 0, 8122, 8, 6, 20, 0]
  - [82, 10, 1.4711625890821238, 3.027311816484335, 0, 8200, 6, 6, 20, 0]
  - [83, 10, 1.2748978171780054, 2.8350821559550634, 0, 8300, 6, 6, 20, 0]
  - [84, 10, 1.165312890932679, 2.893661228777846, 0, 8400, 6, 6, 20, 0]
  - [85, 10, 1.808462427675127, 3.1247602401500627, 0, 8515, 6, 6, 20, 0]
  - [86, 10, 1.348493985146889, 2.6864414740753184, 0, 8600, 5, 6, 20, 0]
  - [87, 10, 1.4271229918805053, 2.569827197604083, 0, 8700, 6, 6, 20, 0]
  - [88, 10, 1.5171788099811685, 2.757373046736125, 0, 8800, 8, 6, 20, 0]
  - [89, 10, 2.198500451659915, 3.194664418935928, 0, 8900, 7, 6, 20, 0]
  - [90, 10, 1.7326212758926556, 3.1542861188610245, 0, 9000, 8, 6, 20, 0]
  - [91, 10, 1.3668343346075047, 2.649607607458154, 0, 9100, 9, 6, 20, 0]
  - [92, 10, 2.403245942379137, 3.3787392291090064, 0, 9200, 7, 6, 20, 0]
  - [93, 10, 1.9463494818242486, 3.150080478190967, 0, 9318, 6, 6, 20, 0]
  - [94, 10, 1.843395273625511, 3.0948582529916373, 0, 9400, 6, 6, 20, 0]
  - [95, 10, 1.8463734887123866, 3.109459380572093, 0, 9500, 9, 6, 20, 0]
  - [96, 10, 1.9530849008288649, 3.1392308268550364, 0, 9600, 6, 6, 20, 0]
  - [97, 10, 1.685667630518458, 3.1736409505524596, 0, 9700, 9, 6, 20, 0]
  - [98, 10, 2.2076537213430742, 3.6903476681167167, 0, 9800, 10, 6, 20, 0]
# checksum fnv1a64 c67e1e50dd2d06f9
