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

rng: 6792804269402463576 7328523523354299288 17773410550648918503 3620283422369479577 10542933937686026874 1762755172303740783 17012223057239639711 10966035124877598045 1220359033363306702 17689077683935396142 2954459500818159184 3005867139119615882 17081137156649583143 16447629895580177700 13466362786332084325 10083927248261536178 7759233491702761477 12248905694322796673 15345010314648516014 4012371014524420646 17616776720795975929 13324136363536619125 1768836982364705047 13327005097571532609 1687325023725970389 8254921526169473108 14865913876563088446 18156391250224620553 7824982570491412295 9079473223419680361 15673278939964953738 11298896629251261648 9693581210954108319 2561371335726635487 5495426922735527976 15448507526638535280 15415564947485397801 15485631196410685868 3866050512334901358 16272031169624520145 13980846536380708831 17747480743465615232 15587885385228907760 11850067307574843117 16301996832104798642 5465765179560497602 10113515385882418588 16256343414773997359 16677773045789058543 9274033677950186797 6793214815492113878 8348338545320360828 8157722455685546160 6725972891820799244 641612728462734533 5489587234547197489 3999879687637294601 16314974463103137816 12084751031211891011 11569439657919450284 387272069375236794 5650449386333436744 10847404114241605106 9943148713111209366 5264875171513758587 6264760224298630102 15588583891197652914 5574957150671563813 8591092473974186833 4756980822394571677 14498082285302869952 12842851586650243728 17403534002031646889 2580071093528451367 3212040012358826215 16786956314353591100 961447497392874772 15238171880991882965 523839991405340177 9726336007992003388 3812489953411405083 13464520653772583683 5351816965779293070 15800673445605518036 15319506008532878577 14258635353272425866 13616284229262491083 3353938189396333400 6270046771488161784 6223133156244876525 4045324756845516928 2340039110181076170 10776970267091818305 16078930680482622209 4448350654157604403 10572807869179130983 6802267645186405990 3111943096630270562 10683433028020292451 14592929163960595644 17996029446311322786 482769101063443785 1551502023346576561 4485799687054311400 18285733636598264062 17613016117844899679 2419328467588541256 6091120696141465014 9432776511715736906 14123851095494438875 8620911533723582468 13745346865774845974 4618401727712055239 15238468834907511626 9542071176552384397 11858124769379717767 3121951157604512391 7820973131690236907 1366865641735021450 8711706894666449599 17958672766737093700 1476756886940543619 13292588396345601671 11607856429493792809 17398798902321957387 15610276836547344186 8806395316613520288 9499610823775836332 10728272458552887266 4209464616938746352 5116104369283584973 11481762310877652433 13482170280397955611 14229232717154428890 17810475573490122854 17592373716017772378 7086957922864822043 10309223793790978742 15736578131639467624 2745755943408535435 256661457054440216 4416204375593690729 1991602628578227172 11662498224600972589 5117660725444315911 3472662095840501314 17296234319406883815 4904844431064117524 923222587974978299 1893999779726969901 8619619671937543985 7839345074731867821 5690785570994682656 2051618087745402378 7912375970895511881 1803937308277767269 8720483196225080949 14186118722956517252 5535494051264049257 7901504186710301317 720469886775768795 2002164852148453586 11905283155575588145 8291668098410281073 13077968017061686314 4605344346706435136 13091085686991291280 5532688072080224368 3238839318569276673 10036931970674064676 782856941446820331 3484080888626043698 10626650170359268695 5357393863086579879 3490385798521336972 6704893815989849352 3142177693951778561 7921375314328069016 7435914626348588059 26063602759567240 12073936744803839970 17927682462889656052 7156344442308970214 17724941848076543376 168639637571409548 14391746305946711362 24239314492748207 17253086507670835725 16947327209753668744 277301633181451424 18263422654359105506 7349262342110096213 2896829475200701120 2953501358782307868 4918447113325705335 3013983305922939855 9703252292933454007 9398000996175770943 13235100032950974503 12932090217132485944 5724327520880898271 13007671921305934076 9588743729721819574 6695012010754565313 4603330709678636203 5169665862898298964 4945927811058081358 3334995809511596432 1485439058622524122 18063854700250441243 5552485941963644792 7029200080280480729 4450510349690437212 11958484881354048930 11648282342601665034 8762826432143223597 12436011671960127339 12711874167821674251 5761174303725709575 3834861526500546663 2391694265425056144 16492550187048508721 15633862595626834826 16300910800799494177 9195429970580081855 10843600369373314069 8409253443142188637 15148040315481875201 13596328190905566339 9880568226088573398 7131675740075773178 15068477948081732762 11581783104510661443 588002235315307447 8926642482992751513 7073892472875374410 17281846602759658736 15937374688703451928 49914223542699189 1578010297481182679 10242839775259275 9058994998057505520 1540355136632680541 8041621812381874865 5930004981733988947 1353449214997402492 8548420155260954249 8435755915314499502 265148867756673748 10112569562429506377 2164412605769118125 5610322038937373255 16290578065879194803 447003112518026578 10188267801970187165 13320421764898247137 4081712496573774443 2418584137576884569 12073108596195272689 2219962335367601448 3443025979779526977 1404632238438648178 7014262736820115004 7086751435120300172 15759820244273206353 16864421231339702444 4232771742254632068 5865978690843539384 2759282314150076724 4536277938065208300 4007947120471887395 7273925706277399441 2063193127780485846 14859416762502005172 5870442449528458787 8101424283290960411 767850103014897814 5617499071863773953 13666511822864592270 15681580649405633668 3130136962974380909 5835760349731961502 10010149042385969206 3159485304555716338 13561304948582267266 6139766550762007190 10044203184791121640 7929461295793848368 6337678805236193025 3728973809276212596 2834505396358363854 8255071618950458822 1148038453168491870 10776712182980393844 7858666621336706508 8020009779868177829 7902386343285687829 7742848517562564190 5010707984265951286 8023744122154732351 17621202885035721632 7587014101062120222 6404964997656406984 1060500957471580164 2372895894578462605 12067349791195579944 2349020771067860359 5039303503482773152 12736873258308340350 3257163903387126970 12590921584512366476 5824042830855058121 85
next_genome_id: 10100
next_species_id: 162
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [3, 14, 30], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 13, 28], [9, 8, 21], [10, 7, 23], [11, 8, 25], [12, 7, 27], [13, 6, 29], [14, 6, 31]]
  splits: [[0, 8, 11], [1, 7, 10], [3, 6, 14], [3, 7, 12], [4, 6, 13], [4, 8, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4629478146134983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.839902320321006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7649953193060057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.136335821383184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.021844815901702716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5232962354360688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7718171210733611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.560126241879962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8685018861917646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8296014386150243, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4248091417281118, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.257416885165381, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.9002475671396817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.012761689944944202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9473068705852067, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9765786019372085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.376630624438537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17407234247927472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.207846107394195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.36086507149789315, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07452100475895684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0942845380446045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2576817671835867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.745124478998755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.011899131576396962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37834261749151565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6725740125788922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4792542396454365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0966677481866967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1923879222701546, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20159132478207986, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.440669052759903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4145866491916177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1533787778816505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.37926767473279677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9765786019372085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0074664124637294, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7923105589634099, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.207846107394195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0857425188230736, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25071774020548493, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5975555054894799, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7064378713823867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.305104398177895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.021844815901702716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5232962354360688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16947575553862682, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.560126241879962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8685018861917646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8296014386150243, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9548881136802395, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.257416885165381, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.9002475671396817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21200471888665567, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9473068705852067, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9765786019372085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2552257783190488, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.30463785572627233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7996475998803465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6491619176933549, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10263798028788473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9014385166146524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9488509490975106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.080595496280922, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.011899131576396962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37834261749151565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.079643554564388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4792542396454365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0966677481866967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8207328109362848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09844744944330808, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.440669052759903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4145866491916177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2345764986904071, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.37926767473279677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14257821558025974, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7816683031111735, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9636915995751179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6655285893941203, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0857425188230736, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4629478146134983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.839902320321006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7649953193060057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.136335821383184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6184309087445206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5232962354360688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7718171210733611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.560126241879962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2785905065989991, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8296014386150243, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4248091417281118, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.257416885165381, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.9002475671396817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.012761689944944202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1302625866849279, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9765786019372085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.376630624438537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17407234247927472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7567029341945357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9601705564207244, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4629478146134983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.839902320321006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9488509490975106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.745124478998755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.011899131576396962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.581646284126942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6725740125788922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.560126241879962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8685018861917646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8296014386150243, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4248091417281118, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.702106004149845, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.9538077290042493, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.012761689944944202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10008132443132811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8238903163717013, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.376630624438537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9636915995751179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.207846107394195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.36086507149789315, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5793830147019251, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0942845380446045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0224685478031688, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.136335821383184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2745147375513429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37834261749151565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6725740125788922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4792542396454365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8685018861917646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9114526699655487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26711705353610365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.257416885165381, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4145866491916177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1533787778816505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9473068705852067, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9765786019372085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.751072866458041, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5410589454756672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.207846107394195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7240617203274828, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1973183015608434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.45021633180565046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6169632834395896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.745124478998755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11276714526771199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2769670085826084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7718171210733611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.560126241879962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1264341015700434, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5489262506446229, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13777150022801643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.440669052759903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.076283062483895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8202236982359572, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.37926767473279677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0198628450685105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.376630624438537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.30463785572627233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.207846107394195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.36086507149789315, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2844006673023521, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0942845380446045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7064378713823867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.745124478998755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.011899131576396962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5232962354360688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7718171210733611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.560126241879962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0966677481866967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5489262506446229, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13777150022801643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.440669052759903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.9002475671396817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1533787778816505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.37926767473279677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9765786019372085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7816683031111735, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34754215620047185, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2624017324178953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8598783964740095, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4629478146134983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.839902320321006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7649953193060057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.136335821383184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2872664577898939, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1584754238544444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7718171210733611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8135686441616563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7639525248722463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8296014386150243, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4248091417281118, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.257416885165381, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.9002475671396817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.012761689944944202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9473068705852067, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9765786019372085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.376630624438537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2772806748162646, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.207846107394195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2690092158455877, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.352740356984219, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.839902320321006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7649953193060057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.136335821383184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.021844815901702716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5232962354360688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41771172525354666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7894119523143155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0404527864887942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8296014386150243, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4248091417281118, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.257416885165381, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.9002475671396817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.012761689944944202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9473068705852067, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9765786019372085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.376630624438537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17407234247927472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.207846107394195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.36086507149789315, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1973183015608434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6118036539415739, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9488509490975106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.745124478998755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.011899131576396962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37834261749151565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6540244620279456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.211699751275171, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6377851010018474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5489262506446229, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26711705353610365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.1704981175544225, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.3649329365422815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1533787778816505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24091062019652004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.550507615309504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7816683031111735, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9636915995751179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.207846107394195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0857425188230736, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6511124116857223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.043385817230035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5896757999000762, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2198819197895667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9191038534362109, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5834580478641125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5217568204320455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6645042719967779, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1984468767989543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03542784659568535, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3264464750946836, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5439164350512251, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1502569294930598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.008252535048348553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.41072625857882006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926192660300439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9284360634205209, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6511124116857223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6984608123606486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5896757999000762, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2550875232048755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9191038534362109, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5834580478641125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7422263017369672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17685881736561315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1984468767989543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.043364266809976, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5439164350512251, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1502569294930598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.008252535048348553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.40451067648468386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926192660300439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9284360634205209, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.171413746124335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.043385817230035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5896757999000762, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2198819197895667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9191038534362109, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5834580478641125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9819628583114939, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6645042719967779, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1984468767989543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9291146112763433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2364807263442037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3384547138338516, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1502569294930598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.008252535048348553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.41072625857882006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926192660300439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9284360634205209, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6511124116857223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.043385817230035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5633883247429595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2198819197895667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9191038534362109, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5834580478641125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5217568204320455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6645042719967779, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1984468767989543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03542784659568535, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 6.317518755245013, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5439164350512251, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9899567385400381, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19044253115148035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.008252535048348553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37751455238569015, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926192660300439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9284360634205209, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6511124116857223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.043385817230035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5896757999000762, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2198819197895667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17820338019037318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5834580478641125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5217568204320455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05599324947763984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1984468767989543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.139915924648632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.021731543346022564, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1502569294930598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9036117274168629, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.41072625857882006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926192660300439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9284360634205209, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6511124116857223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.043385817230035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5896757999000762, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2198819197895667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9191038534362109, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10831144905831447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1264397868727, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6645042719967779, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1984468767989543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03542784659568535, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5439164350512251, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1502569294930598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.12195336430032377, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.38799182565712304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.025887876108516727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926192660300439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9284360634205209, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43846845317417027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0321572236301898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8412158141340277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.723890836328909, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3912908322507211, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9133416621307172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9598288743260088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12712202771241254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7054487738814391, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07507099971713738, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33010917333223666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2289176252826282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4395123486597745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8412158141340277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.723890836328909, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0371612409726088, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6063360655620155, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7326252430542616, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7634474281947515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12712202771241254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.7366818941884987, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7054487738814391, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.102029066070364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.470587494741884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4851038231864715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14240656233354543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0690059795435278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07908952767339583, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8651766272064911, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -5.191549427724155, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.435908242372033, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2277611156016848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07595668990603133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1463117435054996, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3618063399168285, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6902028156756037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8476559603120628, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9177631420264404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3889119244553807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4851314190454905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29057210234761044, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1463117435054996, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0395904110305025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.092208473703009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.393806579938288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17673649597765362, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.46288158253136946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7636546721257531, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2401147546110878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8907221133139485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7065893526387133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.198248451242177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5080359875532114, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05159854601727909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0321572236301898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8997906929359953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.183319649727568, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1151820322555015, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4972216496639275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.28692393859042614, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.3233268034913155, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0321572236301898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.368594362709982, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.40999845283423497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35759882589002395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.75994943194194, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7734321078844921, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5809265379563473, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2560160208745458, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3759516975073058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6765711389908462, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.104720475874654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8692205948684318, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.102029066070364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.470587494741884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.684059759667917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.930527408150745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.557507969523995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5261469229822806, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.024445922114595953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.497094748589237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7325966299338096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9728186027357999, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.514766224071675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44344521114733326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8659072516305434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6930707871404116, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.277439853296789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35747809906543215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0395904110305025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.103335216686926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7815941119906215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.393806579938288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17673649597765362, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6434225232157249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.446693786655369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8121903198237035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4386361174510086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2401147546110878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.567671983626276, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6071878056809082, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.631301614926154, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7485136426108454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21636984181460905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5116018164576035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6159574269088117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2196962249132164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.051730913920715715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1191633338672506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3859758707529415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1789201065147099, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7668954402092689, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7820919452414823, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4607611897484246, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.631301614926154, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6844215910481167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0321572236301898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.368594362709982, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6475703745670185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7429619148144359, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.40999845283423497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0944352327118878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.557507969523995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.935190595828891, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.252953069024286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8700388498832434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8645758329347826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0321572236301898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5266541005356268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.305353969045408, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3859758707529415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -5.604801341835253, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5460300477772428, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5607077872185, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1297203669211524, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7211452868134016, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3208788191819465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3303132211082659, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6565715246007509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16152495503109862, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3828265244486266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3639364207536686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3973225091423114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3859758707529415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9133416621307172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8067859599267293, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0938568706669774, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12712202771241254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7737389137896833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0188052309555298, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.102029066070364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22667500391856854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09139558977084061, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.684059759667917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.557507969523995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8651766272064911, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7325966299338096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6713768383059278, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2277611156016848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0314008821658778, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.626144325232748, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.429280252056075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1506906868164366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7504415629296097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0255900688909394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8052544427516857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0326601095607255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8761060071359805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.357746525077343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45159994764693756, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.22993764759123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37774817654712867, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06744013487906392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4008305531541168, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.566840447150248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0556857851365842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7273340810584646, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2350562334451793, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.216492192619743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5984991660578762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7504415629296097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40743637186469334, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8052544427516857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2457619160056823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3200270342429814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2361527728741193, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7245664110832007, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27082622597972583, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.22993764759123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37774817654712867, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2864882420767725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4008305531541168, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8796441079705661, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0556857851365842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7901852478038343, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2350562334451793, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.429280252056075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1506906868164366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.016643069337800798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0255900688909394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0370272456727965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08198675768360164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8761060071359805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.357746525077343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45159994764693756, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.22993764759123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37774817654712867, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06744013487906392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5649992653952111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.566840447150248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0556857851365842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7273340810584646, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2350562334451793, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.156292211850174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1506906868164366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7504415629296097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0255900688909394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8052544427516857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0326601095607255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8301704588703486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.357746525077343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6076774807841574, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27082622597972583, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.22993764759123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37774817654712867, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06744013487906392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4008305531541168, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.566840447150248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0302575743182698, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7273340810584646, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.614034269741931, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.429280252056075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.024136183944577, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7504415629296097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24086853848694667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8052544427516857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2457619160056823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6419961571519511, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.357746525077343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1324535850693587, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27082622597972583, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.795059908358742, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37774817654712867, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4914128973070562, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.048470634989731476, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8796441079705661, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0556857851365842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7901852478038343, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7428557462657044, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6516046810776057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1506906868164366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7504415629296097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0255900688909394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8052544427516857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0326601095607255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1947947237110883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5825372894181684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45159994764693756, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3262874241167495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5172844963922567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06744013487906392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4008305531541168, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.189655830509676, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0556857851365842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8617866439766275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2350562334451793, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.502319371543809, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7814355494643452, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7504415629296097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47936745436267997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5398641801401748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0367098452403352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8761060071359805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.366929267672152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45159994764693756, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.22993764759123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37774817654712867, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5776015357610869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8649575911644334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.344656752704702, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.566840447150248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0556857851365842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7273340810584646, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2350562334451793, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1440707223922203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9485968570292188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41791553339846244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.238288357777171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03343810684150318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9901528393297744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14018072218068323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1378837461492064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4375500396236539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4485872189030387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21796296185704156, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6408843015623551, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9936374490895882, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4220009788647179, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.535585888828771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.98619560717841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5726771868748721, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.179069124922767, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0189878510502806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07757811894926978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9485968570292188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3509282374414123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.238288357777171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03343810684150318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9901528393297744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6306515523300504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1378837461492064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4375500396236539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4485872189030387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7304067959774437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.37343414445655865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4375436489342983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4220009788647179, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.50827433493497, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8538763854121147, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5726771868748721, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.179069124922767, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0189878510502806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07757811894926978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3373447683953206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41791553339846244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0745795899909387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12284304915312504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3405481437145095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14018072218068323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10208666193189998, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4375500396236539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4485872189030387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7304067959774437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6408843015623551, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12395102995313301, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.640891746817712, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.535585888828771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.98619560717841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0644159421947033, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.179069124922767, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0189878510502806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1440707223922203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9485968570292188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41791553339846244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.238288357777171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0739821076255501, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9832234245947782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5636776742389001, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3490641035057044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4375500396236539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4485872189030387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21796296185704156, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0093928020357144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9936374490895882, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4220009788647179, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.535585888828771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8588172527676594, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5726771868748721, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.179069124922767, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0189878510502806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.42019159399671147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9485968570292188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6594999062972913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.238288357777171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03343810684150318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9901528393297744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14018072218068323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02086052320870757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4375500396236539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4485872189030387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21796296185704156, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6408843015623551, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9936374490895882, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2719219290067658, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.535585888828771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.98619560717841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5726771868748721, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.019151686222829, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0189878510502806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7767678515967329, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13982480066467956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22638840627450305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.586212194995093, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3662507460677418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7665819033393206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06190749349669136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8388541910720488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.00041330489699378803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03756865788002614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09949334931725423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9106660753443923, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.380466668389108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39317895199222147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4734312072021277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09038702568926671, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9085587938998222, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.30103844826679205, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1081042546082034, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2007932694982925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1193573339020984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4599832757693716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5913894484064843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10987917628013055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6429522617714953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.911097722417184, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.00826162371458683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7500581770052429, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6460661104142169, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03250540017098302, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8321611219493972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1193573339020984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7069543966241478, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3637142298699304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4599832757693716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5913894484064843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5040671168674542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3424526866473716, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9086339504438945, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6429522617714953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.00826162371458683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04271916016841626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1880186069752696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2307232430856308, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.528582095202693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6053461658533571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1407754002110018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4599832757693716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5913894484064843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2331130817508863, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5215024063747906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6429522617714953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.108776689946233, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5632143252550932, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9409311307216705, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9261313283118222, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07326158280123403, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3626444102320066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1193573339020984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4599832757693716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5913894484064843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10987917628013055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6429522617714953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.00826162371458683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9543288195093657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7537637314719945, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1928830988764403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1123395238172056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1193573339020984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8982428753508738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5913894484064843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1415131530524726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7450476464367201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2834373943090802, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8838370270888012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3450965974061192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9543288195093657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.137102500030571, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1193573339020984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6148436555684287, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.007832449092159632, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5133041840089763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10987917628013055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9234512375477382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.033382048063705594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.00826162371458683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9543288195093657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7177163142268745, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6397637596101922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1193573339020984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.43936045371941224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4599832757693716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5913894484064843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7180638231416407, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10987917628013055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6429522617714953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.00826162371458683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.40769582539574795, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9543288195093657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9064111352028652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2719105807556121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1193573339020984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35120308322842686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4599832757693716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1739891843111987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10987917628013055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6429522617714953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.7904674650484638, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.00826162371458683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2487878698458179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9543288195093657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12334138970633629, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25322337998925987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6616264476862407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1193573339020984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20307534654114653, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20213949782819662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5913894484064843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2452155338864292, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9465114871931664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6429522617714953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -5.278050442152587, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06252269112712844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40497971581483355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9543288195093657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6372629288732169, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6047236145828082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1193573339020984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.614997718683248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7406346153425301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5913894484064843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2091348424742177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10987917628013055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6429522617714953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.00826162371458683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12459336987761443, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9543288195093657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5359382083760491, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5176068066764759, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1193573339020984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6753693283786024, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7380779892727152, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5913894484064843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10987917628013055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6429522617714953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18350290070449524, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9543288195093657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.055669064901221, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7363145397366742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1193573339020984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.395265254798259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2231125614436269, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.495363071700212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10987917628013055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5102771879929575, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.811749092624952, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6592401950515924, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.12957349953776964, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47580652365300036, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9543288195093657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1193573339020984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8776707363635561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4599832757693716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0663298888434103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10987917628013055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6429522617714953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.572411267677597, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.00826162371458683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6050539233322334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4045395767954392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1193573339020984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1826832136562851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4599832757693716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5913894484064843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.174249190202347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34720855862695577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03137271633895655, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29995770023266205, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5533245737944117, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9543288195093657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3289065423052031, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.225167278138047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6837070502851306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1193573339020984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4599832757693716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36177842963789275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7937757184669183, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6478576120317883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.00826162371458683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8426846037216933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9543288195093657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9041858346873899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4969013598768881, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1193573339020984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26387300249639056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3793440965228705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5913894484064843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10987917628013055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.098588985835465, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5246239461083246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.00826162371458683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17574530042075437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.899741188386172, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9809554724110175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1193573339020984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6529793800424069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4599832757693716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9766792233368888, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10987917628013055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42575604463848965, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7841209511747097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.00826162371458683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9543288195093657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4839879746414286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14602321087533815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1193573339020984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14076239997782192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22839971047198143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.016797438191288483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5913894484064843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47755108877567565, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6429522617714953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.00826162371458683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7549699510853872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.913147082265982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1193573339020984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06003016418663726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5913894484064843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3481016126974719, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10987917628013055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6429522617714953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.00826162371458683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9543288195093657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5850836999682634, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4599832757693716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5913894484064843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10987917628013055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6429522617714953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.00826162371458683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9543288195093657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5298729223629148, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.123185814628889, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0343028666176033, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5614886438348681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24091069380469277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7584457806277164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5586555954182455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2195499123797371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7340700756601349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4848914665614814, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17842939835921323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06744013487906392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2382188038780444, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9676444362928671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0859834035491898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0830157096871433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0822730095925259, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5614886438348681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9275878338504998, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3501002709879772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0326601095607255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0015313023166060868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2979295618899167, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.873945154591872, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9711638085491661, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06744013487906392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5062337953014596, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0861949387571244, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0859834035491898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.332140799523184, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47758914788956985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33914010322695565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5614886438348681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6831326173414722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3565629613410741, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0326601095607255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46957653464583604, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2584839794386231, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34394770123077345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06744013487906392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5062337953014596, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0861949387571244, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0859834035491898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7185389495134066, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5614886438348681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5959674453239541, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3129268683507815, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0015313023166060868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7340700756601349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5474659811675122, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17842939835921323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06744013487906392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5062337953014596, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8334632809349807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.54947180602605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4227600413385124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6722606625617865, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8108393818686013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6831326173414722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0326601095607255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0015313023166060868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7340700756601349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1323750155762717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.060904967491935594, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9250596737487047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5062337953014596, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0861949387571244, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0859834035491898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6058507338625516, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.72459663419585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5614886438348681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0013560797482848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0155790751348146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8562973052673013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0015313023166060868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7340700756601349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17842939835921323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06744013487906392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5062337953014596, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9596735893163053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7000499070209678, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0859834035491898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5614886438348681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6831326173414722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1745230077064686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0015313023166060868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4937099631830741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.23040052077408968, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.437538881764163, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16748254528565387, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5062337953014596, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0861949387571244, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0859834035491898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3471351177614228, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23001911915715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5614886438348681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6831326173414722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0326601095607255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0015313023166060868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7340700756601349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8521583116803129, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17842939835921323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06744013487906392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.40501102933275734, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16355451531616638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0861949387571244, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.7408085641815103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.26944117495245673, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5614886438348681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6707942686121953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6831326173414722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0326601095607255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0015313023166060868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7340700756601349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.451147586297187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17842939835921323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06744013487906392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5062337953014596, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1958221844215746, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0861949387571244, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0859834035491898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22702177608321394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5614886438348681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5297459847962207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0326601095607255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0015313023166060868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0721329221076688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5000818919524537, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17842939835921323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.35922180472897236, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3204394217517298, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.8981498219603496, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0861949387571244, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0859834035491898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.347576599502545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5614886438348681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6831326173414722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6352272722584571, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2940981203995023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0015313023166060868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5461692273290326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11756420918046862, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17842939835921323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06744013487906392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5062337953014596, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0861949387571244, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0859834035491898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3383557663590499, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.241612906524131, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6831326173414722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0326601095607255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0015313023166060868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7340700756601349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.060408409365667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17842939835921323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17087610459939812, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5062337953014596, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7260190508465743, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0859834035491898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1079759072812134, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5392440204693129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7108595574058727, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4612194219758516, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6831326173414722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0326601095607255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0015313023166060868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4382626792971185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.010240073971111152, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17842939835921323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5417761031621298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5062337953014596, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.944386819693343, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0861949387571244, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0859834035491898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5614886438348681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5922257580298238, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0326601095607255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0015313023166060868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7340700756601349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9104138590993796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17842939835921323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06744013487906392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5062337953014596, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0861949387571244, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0859834035491898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.774726672225028, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5291959399231124, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.239670725675159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.043385817230035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443415374144352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5787887485107615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4160279232501391, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45951866599079133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8841609518419058, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.995276686057345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5667146051531975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0767517352271088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1440648445459245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6248335837224216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04770061062352976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9939003430955753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.497864100287109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6771017552594671, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004987661353522854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4800078871356175, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7649873061015797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.043385817230035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443415374144352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5787887485107615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6310912611884798, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.845332196574111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9031407911197515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.995276686057345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.486494161265628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865772654547539, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1440648445459245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6248335837224216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.497864100287109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0368630885665517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004987661353522854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4800078871356175, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.239670725675159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.169633482050741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3989059721556562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5787887485107615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19773716120175455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7545111722875901, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4096664208023808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.995276686057345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.486494161265628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865772654547539, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1440648445459245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6248335837224216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.497864100287109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4915545080644068, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3022736839244078, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4800078871356175, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.722989355202985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.043385817230035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443415374144352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5673983787369213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19773716120175455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.845332196574111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679753288581412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.995276686057345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9443979403274851, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865772654547539, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1440648445459245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6248335837224216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.497864100287109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0368630885665517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6696564738810418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4800078871356175, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4406119992039401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8174918897174224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443415374144352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12656093981520372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9638609783050788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5024065729341658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679753288581412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.995276686057345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.486494161265628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8036616533983356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1440648445459245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6248335837224216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.497864100287109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2933894305798486, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20524003863287038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4800078871356175, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2452668441288335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4994133064856046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443415374144352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5787887485107615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19773716120175455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33967767652017955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679753288581412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.995276686057345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7488471132687136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865772654547539, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4317455212308968, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1440648445459245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.42382376533600274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.497864100287109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0368630885665517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.019938743088442443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4800078871356175, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.239670725675159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.043385817230035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3999977127216121, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7583622206145975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19773716120175455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.845332196574111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679753288581412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.995276686057345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4489904983157826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865772654547539, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 6.168178864595919, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1440648445459245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6248335837224216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.497864100287109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0542025369035397, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.32403993094303785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4800078871356175, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.239670725675159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.043385817230035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2385190584831517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5787887485107615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19773716120175455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.884029306670494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05813938116452644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9202574604178269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.486494161265628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865772654547539, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1440648445459245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6248335837224216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1100080592012755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7178957947837354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.463351283226922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4191883251758863, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4800078871356175, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1762581186370142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3972340637798246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5378074972240956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5787887485107615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19773716120175455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.845332196574111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679753288581412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.817338735178715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2968056099330205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1040143032956204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6929358177130094, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1440648445459245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6248335837224216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.497864100287109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0368630885665517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004987661353522854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4800078871356175, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.239670725675159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.043385817230035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443415374144352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7428196224215131, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07986497429154665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33399621806101454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6745231882004219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.995276686057345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.486494161265628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865772654547539, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1440648445459245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6248335837224216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5218651116807127, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.31854488643287726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0368630885665517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2095978014873291, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4800078871356175, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.239670725675159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.043385817230035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443415374144352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4977227223458036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12791685849680992, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9483138948334824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679753288581412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.995276686057345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.486494161265628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865772654547539, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1440648445459245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8298181623523996, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6887221079060937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0368630885665517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.018218822972187285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25309038074112256, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.239670725675159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.434298307448926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443415374144352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5787887485107615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19773716120175455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.845332196574111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679753288581412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.995276686057345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.486494161265628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865772654547539, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.045287729063371, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1440648445459245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.05874426904153984, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.03830498680397035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9010082130304582, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.497864100287109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0368630885665517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.11316579714302007, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4800078871356175, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.239670725675159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.043385817230035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443415374144352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5787887485107615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19773716120175455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.845332196574111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679753288581412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.995276686057345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.486494161265628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6560628836809199, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1440648445459245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6248335837224216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.497864100287109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0368630885665517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004987661353522854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4800078871356175, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.239670725675159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2707115655672343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443415374144352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5787887485107615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19773716120175455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1762564446351487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679753288581412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.995276686057345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.486494161265628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865772654547539, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.296310616839396, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1440648445459245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6248335837224216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7957264482980955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.497864100287109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0368630885665517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004987661353522854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4800078871356175, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.239670725675159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.043385817230035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443415374144352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5787887485107615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19773716120175455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.845332196574111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679753288581412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6170971321061474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.058922502531566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865772654547539, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2181130938531948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.156763000631819, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6248335837224216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15311492985388053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.497864100287109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0368630885665517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004987661353522854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2080649431935092, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.239670725675159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.114262452067698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5353680030468183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3066083228048747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19773716120175455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.845332196574111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679753288581412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.995276686057345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.486494161265628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865772654547539, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.501262528543, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1440648445459245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7869130018662516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7356743498619973, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.497864100287109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0368630885665517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004987661353522854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4420934430194885, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.239670725675159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.043385817230035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443415374144352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5787887485107615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19773716120175455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.845332196574111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679753288581412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.995276686057345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9560876109471517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865772654547539, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8719897585175616, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6248335837224216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5406551936745125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0368630885665517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004987661353522854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1589652072200632, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.239670725675159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.043385817230035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443415374144352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0015862400668338328, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3433108085316504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1097346679286437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679753288581412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1576218547862016, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.486494161265628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865772654547539, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1440648445459245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4896334037025446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6871368093227739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.497864100287109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5725252078945564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004987661353522854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4800078871356175, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.239670725675159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.043385817230035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443415374144352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5787887485107615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.146346716668116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.845332196574111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679753288581412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1826266659316156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.486494161265628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865772654547539, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16236020300766185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1440648445459245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6248335837224216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5553960303091152, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3252262811754982, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42519878124710064, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004987661353522854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4800078871356175, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.239670725675159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.792416655180794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443415374144352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5787887485107615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12902118881413716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.845332196574111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679753288581412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.995276686057345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.486494161265628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865772654547539, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1440648445459245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6248335837224216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.497864100287109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0368630885665517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004987661353522854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4800078871356175, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.239670725675159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1764653518158705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443415374144352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5787887485107615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19773716120175455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.845332196574111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679753288581412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.995276686057345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.486494161265628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865772654547539, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.324261339102774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17345471914428945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6248335837224216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.497864100287109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0368630885665517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6604907558967354, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4800078871356175, enabled: true}
species:
  - id: 87
    best_fitness: 10
    last_improved: 76
    created: 65
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011]
    representative:
      id: 9907
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.00621969329721, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.0942845380446045, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7649953193060057, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.7157061735818364, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.021844815901702716, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6614063229785581, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0353793317436828, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.015662232301486723, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8685018861917646, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8296014386150243, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4248091417281118, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.440669052759903, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.4145866491916177, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.012761689944944202, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9473068705852067, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.9765786019372085, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.376630624438537, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.30463785572627233, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.570135688511155, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.36086507149789315, enabled: true}
  - id: 115
    best_fitness: 10
    last_improved: 93
    created: 78
    members: [10012, 10013, 10014, 10015, 10016, 10017, 10079]
    representative:
      id: 9917
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.6511124116857223, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.329178428556078, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.4674796671660045, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8058742708581472, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3871604243595128, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.07243023254077385, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9079921214965854, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0727851619364268, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.1984468767989543, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2117661487537112, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.821284505272438, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.1510951789491697, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.1502569294930598, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.33930093239956216, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5032291504773901, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.41072625857882006, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6926192660300439, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.3548773060971553, enabled: true}
  - id: 137
    best_fitness: 10
    last_improved: 86
    created: 86
    members: [10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10054]
    representative:
      id: 9932
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.18460270147937452, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.04228578273507426, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3304725948562769, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.557507969523995, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.1371852815401646, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9598288743260088, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 143
    best_fitness: 10
    last_improved: 89
    created: 89
    members: [10032, 10033, 10034, 10035, 10036, 10037, 10038]
    representative:
      id: 9953
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4044253726927258, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.6624511376244886, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.1253731912102642, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9018882715705272, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4804228468244285, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0326601095607255, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7212810216106256, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.357746525077343, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7100142246703436, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.22993764759123, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.48908957184088986, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.15764482934218732, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.6913192416359824, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.4758426667718967, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.5511019033452076, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6585297105521714, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.04347465484698332, enabled: true}
  - id: 149
    best_fitness: 10
    last_improved: 94
    created: 94
    members: [10039, 10040, 10041, 10042, 10043, 10065, 10068, 10069, 10071, 10073, 10075]
    representative:
      id: 9955
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.4492476716178585, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.41791553339846244, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.0745795899909387, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6110181990240571, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.14018072218068323, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5422473403779349, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.4485872189030387, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7304067959774437, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0371612409726088, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.48665519726638995, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.4012297161148259, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.535585888828771, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.1801649948601303, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.0535412525797434, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.046375926635341846, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.930712956158213, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5080359875532114, enabled: true}
  - id: 156
    best_fitness: 0.8483851753373537
    last_improved: 97
    created: 97
    members: [10044]
    representative:
      id: 9979
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7767678515967329, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.13982480066467956, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.22638840627450305, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.586212194995093, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3662507460677418, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.4643054208014483, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.06190749349669136, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8388541910720488, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.17727897601171655, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.1327927701481233, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.3442768266986674, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9106660753443923, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -4.651429029675137, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.39317895199222147, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.36772413662179904, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.09038702568926671, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.4631051485269047, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.30103844826679205, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.9646452199263271, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 157
    best_fitness: 10
    last_improved: 98
    created: 98
    members: [10050]
    representative:
      id: 9956
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.0745795899909387, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9901528393297744, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.9836883056797103, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.610347185732755, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.393806579938288, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.5368595127470357, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0371612409726088, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.031571612146254424, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5184435490534223, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.860577513652779, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7634474281947515, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.046375926635341846, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.0189878510502806, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.1181272240171776, enabled: true}
  - id: 158
    best_fitness: 6.5245438659160815
    last_improved: 99
    created: 98
    members: [10066, 10067, 10070, 10072, 10074, 10076, 10077, 10078]
    representative:
      id: 9966
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5614886438348681, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6831326173414722, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0326601095607255, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.0015313023166060868, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7340700756601349, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.17842939835921323, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.06744013487906392, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5062337953014596, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.0861949387571244, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.0859834035491898, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 159
    best_fitness: 9.845914199518578
    last_improved: 99
    created: 99
    members: [10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9915
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.239670725675159, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.043385817230035, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8443415374144352, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5787887485107615, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.19773716120175455, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.845332196574111, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5679753288581412, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.995276686057345, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.486494161265628, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9865772654547539, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.1440648445459245, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6248335837224216, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.497864100287109, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0368630885665517, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.004987661353522854, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4800078871356175, enabled: true}
  - id: 160
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10045, 10047, 10048, 10049, 10051, 10052, 10055, 10056, 10059, 10060, 10061, 10062, 10063, 10064]
    representative:
      id: 9971
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.1840194121035885, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3831554709211025, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6529071830653113, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.44330863791854813, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.9000015682158984, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9402383931222291, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.212581144485672, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5816431181268569, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.3201143748857564, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.17646573041871402, enabled: true}
  - id: 161
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10046, 10053, 10057, 10058]
    representative:
      id: 10046
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.03250540017098302, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8321611219493972, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.1193573339020984, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7069543966241478, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3637142298699304, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4599832757693716, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5913894484064843, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.5040671168674542, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3424526866473716, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.9086339504438945, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6429522617714953, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.00826162371458683, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.04271916016841626, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.1880186069752696, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.2307232430856308, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 321
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42791636929363785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.092390819215583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08375089755679532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2572701340961961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.356481796124831, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5645760365245742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.059834799711482714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.091460583498594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.913682659546535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7294479199165835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8680723967208613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21495213815883063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20649690288185307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.00045104738979429015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6703536769055247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19398150076821907, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4119859445581726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24088340847325268, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9231236986436744, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20957728604194004, enabled: true}
history:
  - [0, 4.377174090425039, 0.04383909384659148, 0.43551706932274914, 0, 76, 3, 6, 20, 0]
  - [1, 4.377174090425039, 0.10110861195804886, 0.5058564232463274, 0, 100, 6, 6, 20, 0]
  - [2, 4.377174090425039, 0.19676775802541024, 0.6657837794860072, 0, 200, 8, 6, 20, 0]
  - [3, 10, 0.8042188258492263, 1.7362661528472263, 0, 321, 4, 6, 20, 0]
  - [4, 10, 1.236709719124522, 2.0343339296050678, 0, 400, 5, 6, 20, 0]
  - [5, 10, 2.3792673306075103, 2.8258400191547786, 0, 500, 7, 6, 20, 0]
  - [6, 10, 1.8639322488768473, 2.7102991431459884, 0, 600, 8, 6, 20, 0]
  - [7, 10, 2.3718363009093206, 3.1278988093984808, 0, 700, 5, 6, 20, 0]
  - [8, 10, 1.886316876774235, 2.77971747645546, 0, 800, 10, 6, 20, 0]
  - [9, 10, 2.4548584218019296, 3.075120316440378, 0, 900, 11, 6, 20, 0]
  - [10, 10, 2.831254016608619, 3.3410606995996295, 0, 1002, 12, 6, 20, 0]
  - [11, 10, 3.0147482987069276, 3.2193602246640762, 0, 1100, 11, 6, 20, 0]
  - [12, 10, 2.900023140289516, 3.3031626704235535, 0, 1200, 10, 6, 20, 0]
  - [13, 10, 3.904310247770811, 3.6187599731152145, 0, 1300, 11, 6, 20, 0]
  - [14, 10, 3.859649415083368, 3.618391379001298, 0, 1400, 11, 6, 20, 0]
  - [15, 10, 2.960429448319001, 3.2650315850696527, 0, 1500, 10, 6, 20, 0]
  - [16, 10, 3.2388924061604007, 3.528125088020774, 0, 1600, 10, 6, 20, 0]
  - [17, 10, 2.4684993035173353, 3.21601652708438, 0, 1700, 9, 6, 20, 0]
  - [18, 10, 2.7183250086979536, 3.402371164431477, 0, 1800, 12, 6, 20, 0]
  - [19, 10, 3.322006360378116, 3.682955074245966, 0, 1900, 10, 6, 20, 0]
  - [20, 10, 3.353271528724869, 3.9400981209216055, 0, 2000, 12, 6, 20, 0]
  - [21, 10, 3.577096395216789, 3.622190176647594, 0, 2100, 10, 6, 20, 0]
  - [22, 10, 3.363884632521551, 3.6234656805213517, 0, 2200, 9, 6, 20.01, 0.01]
  - [23, 10, 3.0927714150611614, 3.6489823798199055, 0, 2300, 10, 6, 20, 0]
  - [24, 10, 3.853599683589252, 3.9038000334215175, 0, 2400, 6, 6, 20, 0]
  - [25, 10, 3.361502160342155, 3.909357940076616, 0, 2500, 6, 6, 20, 0]
  - [26, 10, 3.341101618354352, 3.720143358183084, 0, 2600, 7, 6, 20, 0]
  - [27, 10, 2.6522758900685703, 3.5393708309622762, 0, 2700, 7, 6, 20, 0]
  - [28, 10, 2.7329868399939024, 3.313432441390595, 0, 2800, 6, 6, 20, 0]
  - [29, 10, 2.4992465334042175, 3.2606218031194354, 0, 2900, 7, 6, 20, 0]
  - [30, 10, 2.734335985029645, 3.2116066929302716, 0, 3000, 6, 6, 20, 0]
  - [31, 10, 2.3546597796619415, 2.883546934545711, 0, 3100, 8, 6, 20, 0]
  - [32, 10, 2.2434556640528664, 3.033338333230788, 0, 3200, 6, 6, 20, 0]
  - [33, 10, 2.615047206837589, 3.2435221629268263, 0, 3300, 5, 6, 20, 0]
  - [34, 10, 2.66438752345158, 2.784515557666984, 0, 3400, 5, 6, 20, 0]
  - [35, 10, 2.354585390992063, 2.7331799738513936, 0, 3500, 6, 6, 20, 0]
  - [36, 10, 2.611789710428992, 2.997003091733044, 0, 3600, 5, 6, 20, 0]
  - [37, 10, 3.1756530208271965, 3.2210999323835705, 0, 3700, 8, 6, 20, 0]
  - [38, 10, 2.532736116327555, 2.9466640108747044, 0, 3800, 9, 6, 20, 0]
  - [39, 10, 2.4777491865710983, 3.147954138051382, 0, 3900, 9, 6, 20.01, 0.01]
  - [40, 10, 2.866858445226695, 3.610054113683999, 0, 4000, 9, 6, 20.05, 0.05]
  - [41, 10, 3.3349804443898865, 3.6270321884762633, 0, 4100, 11, 6, 20.15, 0.15]
  - [42, 10, 2.8206788242763094, 3.2752040158046904, 0, 4200, 10, 6, 20.1, 0.09]
  - [43, 10, 2.956802865988099, 3.3970474541290634, 0, 4309, 10, 6, 20.07, 0.07]
  - [44, 10, 3.0154745070152673, 3.4315104431399006, 0, 4400, 11, 6, 20.18, 0.14]
  - [45, 10, 2.9715824606463013, 3.283284293456003, 0, 4500, 9, 6, 20.09, 0.07]
  - [46, 10, 3.00845121514738, 3.5077956509370742, 0, 4600, 11, 6, 20.1, 0.1]
  - [47, 10, 2.959168172965968, 3.247287384698693, 0, 4700, 13, 6, 20.13, 0.11]
  - [48, 10, 3.5302622033604085, 3.4870420395014783, 0, 4800, 12, 6, 20.1, 0.08]
  - [49, 10, 3.3627884965674584, 3.499050049061934, 0, 4900, 13, 6, 20.14, 0.13]
  - [50, 10, 3.5978732081788354, 3.674138924512596, 0, 5000, 9, 6, 20.08, 0.08]
  - [51, 10, 3.166023590272035, 3.5616422458769716, 0, 5100, 10, 6, 20.11, 0.1]
  - [52, 10, 2.8872118303889773, 3.4497469237225773, 0, 5200, 10, 6, 20.13, 0.09]
  - [53, 10, 3.598256375429004, 3.7417641709379272, 0, 5300, 11, 6, 20.1, 0.08]
  - [54, 10, 3.2209865154253627, 3.62410896340169, 0, 5400, 11, 6, 20.08, 0.07]
  - [55, 10, 3.142175452565782, 3.4815728690294, 0, 5500, 9, 6, 20.09, 0.06]
  - [56, 10, 3.1483011240054837, 3.6537037414007, 0, 5600, 8, 6, 20.16, 0.11]
  - [57, 10, 3.54443948462389, 3.6161693099006227, 0, 5700, 7, 6, 20, 0]
  - [58, 10, 3.8039526437817788, 3.680685409664123, 0, 5800, 7, 6, 20, 0]
  - [59, 10, 3.619416380850374, 3.4308319912642298, 0, 5900, 6, 6, 20, 0]
  - [60, 10, 2.9293262916710336, 3.538767332048298, 0, 6000, 7, 6, 20.01, 0.01]
  - [61, 10, 2.990932927150226, 3.381814881925234, 0, 6100, 9, 6, 20, 0]
  - [62, 10, 2.656732667862294, 3.19306515310932, 0, 6200, 10, 6, 20, 0]
  - [63, 10, 2.421233584289174, 3.0832803128500657, 0, 6300, 10, 6, 20, 0]
  - [64, 10, 2.7435078097267973, 3.389273776170682, 0, 6400, 11, 6, 20, 0]
  - [65, 10, 3.437643851251494, 3.5216349515601255, 0, 6500, 8, 6, 20, 0]
  - [66, 10, 3.776917346790502, 3.7218411217252503, 0, 6600, 6, 6, 20, 0]
  - [67, 10, 2.509106692827927, 3.2543018363309058, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 2.353355449720927, 2.6576400639510704, 0, 6800, 11, 6, 20, 0]
  - [69, 10, 2.358496180035275, 2.8204183021868667, 0, 6900, 12, 6, 20, 0]
  - [70, 10, 2.5309624512723783, 3.0104677003808136, 0, 7000, 10, 6, 20, 0]
  - [71, 10, 2.874806967802373, 3.2607536826539874, 0, 7107, 11, 6, 20, 0]
  - [72, 10, 2.5480485141275024, 2.8402450663510606, 0, 7200, 14, 6, 20, 0]
  - [73, 10, 2.884780580511343, 3.0963098652034216, 0, 7300, 12, 6, 20, 0]
  - [74, 10, 2.9359812618584904, 3.1738295637129768, 0, 7400, 12, 6, 20, 0]
  - [75, 10, 3.464258193998815, 3.524010168233722, 0, 7508, 10, 6, 20, 0]
  - [76, 10, 3.020012659568648, 3.451319709277264, 0, 7600, 14, 6, 20, 0]
  - [77, 10, 3.326427447865744, 3.5318750700950727, 0, 7700, 15, 6, 20, 0]
  - [78, 10, 3.0592033051767293, 3.488707529617009, 0, 7818, 17, 6, 20, 0]
  - [79, 10, 3.581651244807178, 3.2468727297436915, 0, 7908, 13, 6, 20, 0]
  - [80, 10, 3.1740984807109682, 3.5125628122872277, 0, 8013, 12, 6, 20.01, 0.01]
  - [81, 10, 2.6606414058293355, 3.2434204091019927, 0, 8100, 13, 6, 20.01, 0.01]
  - [82, 10, 3.0657057750883085, 3.2777277122567425, 0, 8200, 13, 6, 19.98, 0.01]
  - [83, 10, 2.7793486244799808, 3.294252743456368, 0, 8300, 14, 6, 19.78, 0.01]
  - [84, 10, 3.8065467540752564, 3.8346643787909933, 0, 8403, 15, 6, 19.9, 0]
  - [85, 10, 3.3786434468048894, 3.751452289997003, 0, 8500, 13, 6, 19.99, 0]
  - [86, 10, 4.12379230460466, 3.6399074896243224, 0, 8600, 13, 6, 19.94, 0]
  - [87, 10, 3.0097339642643313, 3.564750722618574, 0, 8700, 12, 6, 20, 0]
  - [88, 10, 3.8850699942588434, 3.7354676030622564, 0, 8800, 12, 6, 20, 0]
  - [89, 10, 3.990733834654081, 4.108143389735855, 0, 8900, 11, 6, 20, 0]
  - [90, 10, 4.028888239054836, 4.012473893062928, 0, 9000, 11, 6, 20, 0]
  - [91, 10, 3.6245195279650675, 3.906742116341252, 0, 9100, 12, 6, 20, 0]
  - [92, 10, 4.192631013251466, 3.888932065076189, 0, 9200, 11, 6, 20, 0]
  - [93, 10, 3.905863895065575, 4.018734330433751, 0, 9300, 13, 6, 20, 0]
  - [94, 10, 4.311035348305472, 4.032207613693943, 0, 9400, 12, 6, 20, 0]
  - [95, 10, 3.8280558976003567, 4.125880988406489, 0, 9500, 12, 6, 20, 0]
  - [96, 10, 3.5975096481643205, 3.9265582840632396, 0, 9600, 13, 6, 20, 0]
  - [97, 10, 3.580335309889567, 3.721376054519487, 0, 9700, 12, 6, 20, 0]
  - [98, 10, 3.4066429632653903, 3.735817779800503, 0, 9800, 11, 6, 20, 0]
  - [99, 10, 5.527079829139597, 4.401237112408958, 0, 9900, 10, 6, 20, 0]
# checksum fnv1a64 e1fdb5c3be2219cc
