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

rng: 6166093465778955737 1563927808554839896 15432410783719624055 2562305095850707789 14136866650670585440 3588411007461902629 5155782970468082200 14307032315831321296 1766401584630456719 16319730902854109977 17114578308102075611 13977866931066629849 9678191928462568580 10754097779260195278 4889680454953215991 3991624960727548081 2056573310367031289 9610322801406461021 3711624555376123028 17448892679724431685 3610337184510733249 15004852442750268959 718866190258687455 16005807420218191140 6492515374254840890 4867638075970224321 10056133227658479459 7867739089309866825 10700968923937003381 12902836457556321443 5725120529489727766 1889117178271136556 6313762778107521879 16136280866826521133 14620556121129691866 13152782455293372226 11358122761164795197 4448269526960476711 13837492880189978951 15629593871168545448 17305287820895559903 420631977166422433 4603832834313447303 5683142685021236613 17767461405892832089 3997385795451152346 107167562542748538 5919655626695346626 1380628096138727105 15790844322188160028 11931119125593601365 2817880710752113340 12748315709200030142 3699569026611873653 1040537202566399992 5247881878730567150 12331764591863527563 9485187625842113567 3241184957731049884 5675885801257710580 1867658824952717301 17745670952177333071 7863488844336729566 5127861494911136483 14513709537246614489 1209387443335512330 6949680488448264650 15417596643964269881 5673032301920805889 15200603544204562487 5276389075340430710 5297850389096920549 362994485833084509 13900093837391781746 18089703653361494537 4086893377966683037 12201131197367642783 3289902443868179745 9312762077974202906 15900645146347002941 4581980652143048286 14780430491192035179 15454626018522240188 5516137039695772264 15613587720419956471 242194604369351736 14170981854453905389 8336579803838694085 10387005664632516140 15611181951461876196 16904723153536234431 16948873757665159214 2670765880062015241 9556429804187421955 10736547241708488517 10900332019270474734 2292307832301963830 2625143960510313191 9416200474763744399 17220463594803923717 4139816176248100084 17359436849128901257 11154220678611941079 8265462436634637119 11731560985718413004 14127895339700989360 13117283726615491539 8648688789757257757 18189677419506025457 6176702366335051721 5783738885030277061 1774280948498149093 4375281926709256833 15261409609635202634 14393111269881485137 12330957492440408176 4590570261558236127 8787369064036571371 3995264407165509388 16550794341119512248 13440943551769951494 1198675913419904427 231882955456150792 7985055132299260594 10362561213084437685 13096770806819873279 3315176420735328015 14071440542754562410 4423150085977951053 3739040491727968316 16630059124620845035 4736311765268070308 1642188625728411358 3407475746469646756 12818167072548095914 4617103228676963086 4419666433127140628 3653813710212327574 8219889714565966512 12052096030368828614 1256785338863258559 9766889576299820355 10471761535723019564 17206071082528275581 6803642922990941623 13727047523988613901 5333950266013477128 5709183407535078410 18034183667896186548 14273061278052268107 6948619528883945386 15946222245563811554 2848481945098906921 15980637882826467280 2660683955626609429 11815312921184045992 5578311512792523306 18093045837091977212 18214969792961580124 6989042580417650903 3470647811885273032 574057429943398505 12278745563682143569 8388819267920856781 13076028121550895288 14528644787054439556 8687913095567703901 16257574783386813435 18382002114120295282 7858260512723221808 7712533119617212609 14663828603922292586 10063488135544666039 9441434844314442220 15039358327556873838 17707985349836534193 12901117378394401024 15352099327673304661 6877261783318781047 16638497174354559205 5402557708514966785 18113871444049035217 11731165690388031522 5496597651405356533 8697761945675216629 10226899169189676742 8620805979732303527 16270630687400821361 9065995203947682969 6154660670162323577 11484870991297492607 13964477594374503407 4137035351351743719 3295720619493745640 16161662838479287044 17903266267455906504 16296209471554265955 12080294106595036435 14598141373579522349 14415147039830655328 18022695837924249918 9396007000191367865 288524417010197461 8663407596194014617 1311819581196056157 16683971655082626480 4373727025783900621 4710745853860172246 10837490340505623515 9266234498777788559 18154941414228233576 15026219550238529180 9022998105393840446 7238270535898520953 2681759839278776346 2470014527601087177 2050842253496276641 9631521847728629252 5203290393572982224 7040088236680569309 1208587790147737288 17559543434950232358 18149287072682916453 15800114137128588173 3298757885811985303 279322450665307397 10036738292990347253 2180705798851793547 4738977944134791374 3200413810532501698 636805461857474362 9764733398131357134 3366369899333766072 17030923978032878548 6251228315773075935 2239388487969389158 7560594757997774493 10764216009160145701 2827443098516156876 5718318696293235511 11756860982142163693 15275876352934720743 1295065841932216968 16247216198080964855 4330070914105389638 2349975207847878433 2886732277771741346 2068637185637165009 15558219644705541173 8162145706099332576 2290123587836460072 10732137114636678159 6015773904877940966 1205064200977429338 12431569932790107698 18296256066878432850 9698479307571457838 11843083497851453971 17591805732030973014 15375257518295153646 576142357019852478 9722940216847241988 10970787756859645323 13765895081402531816 14003223743390686510 3837562056655382525 9386006740538086939 8372542481518853419 18037144540587032054 17240086654851424387 14992006481765674021 4063242688544866303 10445060307513785815 5090276376336572177 4832609840002977868 12638150492076216166 13574649290245295971 6308560531577133192 1670785944149603418 15791238713123025507 17820668427422361971 18317256628319931945 13189388830815298650 4724740361777907174 4964221012877723183 14265164560140415526 5086902272714036759 14975485644312921257 7166139779188392375 10968143150225548301 2468742597814812347 2982502735453252594 18341904213067636741 11493917443736099887 5192753575300934689 11532355163347110809 8718010992964458534 1220758457571320500 9135058775806331909 14069887076123325690 17141184590407590263 2639163679285593136 10853036336514113214 12841368716952048993 9774947403552446506 5486150847941304698 8693857398710101452 2201263308174015015 8586676617621574450 697093257071674736 13867534685812143930 7531730438116229293 96
next_genome_id: 10100
next_species_id: 218
threshold: 6
innovations:
  next_node: 16
  next_innovation: 34
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [1, 10, 22], [1, 13, 28], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 15, 32], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 14, 30], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [4, 12, 26], [9, 7, 21], [10, 5, 23], [11, 8, 25], [12, 6, 27], [13, 8, 29], [14, 6, 31], [15, 5, 33]]
  splits: [[1, 5, 10], [1, 7, 9], [1, 8, 13], [2, 5, 15], [3, 6, 14], [4, 6, 12], [4, 8, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34645705852984165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2544913644303186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3252539783381836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6061665375406076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5577059406966575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7748328653435699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4345430605473252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734292733345009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3393855025096495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 10001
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6163477933539327, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6933179404413189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879039051186005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8551402835028632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.603928643741197, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.014488767653284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20273797608567234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4847559665329522, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8708305078655368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1464629340231687, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.61593439874186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.305734696084667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.667154418083718, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14251811084879662, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.453861492275223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3554830731164549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.042995268428538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7881602094584275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3597604766379066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2020805895398179, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6177487412913851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8988480455766534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7481296611346906, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 10003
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
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8349672044525889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3046458463397341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6792529289973317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0730580222270467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3231970803245572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6842878023897709, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8124048742841828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3314416600412383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5759271468564379, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09627528298936583, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04732963291965109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7682982375952205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.046662339025258265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2625554095443339, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.217731190548542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8520711127305265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1304376825457028, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11198663652252341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.089475231705439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7460448595662668, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.961438828241078, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.109371525686318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5738266382936765, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27617517554090476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4540433116957767, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3941934339364131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3942399074645781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0621180989809524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11608684334361719, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6819956566348577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18940516373067906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06186985566607206, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7367896001061951, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1944146321627704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4033454580924928, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22620707360210957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2126640122964638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.805409311279595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24686247557556362, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1923203703884937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31206429340634356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7536069344924026, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.331664944577386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7127902210814898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9790723021605061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.27459058863373903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.052583215133386596, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8811374158059488, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.093059362201884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11407941840625668, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2409880262053188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.854367073081632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3554830731164549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3248319436589906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.77870051304424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0209618780060574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3380333727551821, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3387791767627384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5038247930074484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7928973230544365, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8688646304769525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6090799102421784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1966799323147002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6082778425096951, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04732963291965109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10231460702548839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8389070392570515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.046662339025258265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42258564998946624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47963355169398963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.030004950301731968, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3839678703949803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3337590247279255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23262914120984285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.961438828241078, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3108325399383354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.831608726560291, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3602759708356277, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.25923056348758, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6293034796078198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3252539783381836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6061665375406076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9985978857732459, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.524267884633908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7748328653435699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.388945413923926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4345430605473252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36212225224854844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.171838772797933, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0086085123321087, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4072438317286615, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.789348399903019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1699478989352752, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5132422858554433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6061665375406076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5138607730800482, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3262220654657162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8255767135143701, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1366051968285675, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22776500308789446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.32232458797885283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5204596917513384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.109371525686318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.305734696084667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0844175407342307, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6004286532793331, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.040761445931384976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05146367002394503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24686247557556362, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9444089303598145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1923203703884937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8428539125619863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.331664944577386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7127902210814898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9790723021605061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.27459058863373903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30657313569130334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9394306970409279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7793405708921344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.644077274424159, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 10012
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9320480244216207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879039051186005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8551402835028632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6729375926568237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20273797608567234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1002363244794537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3262220654657162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.060936754943546195, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.007025831470470423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.305734696084667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7207232347643907, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2847070643672728, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771056055304321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24686247557556362, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48014205643536456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1772884994502354, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15548532435739412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.4031090348544524, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34455276572802945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22740140647695894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2686821428147379, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1084489267439341, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7793405708921344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14246056120011275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771056055304321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3942399074645781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9647200526654687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6965378433629905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6819956566348577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18940516373067906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.058546575059153616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.028387845951017454, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6374709993594543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.495330704286531, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30925621047260865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5835807732619533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.849144116825634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.329573051607297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22423252466588245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9169332289163873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4906883965970286, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06378124690099442, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5577059406966575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7288487833176207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3262220654657162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8518662660393108, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6615522431620872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18870001000153885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.434279348317221, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.111740355938207, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.486523529376561, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30925621047260865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0797927960887117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3554830731164549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879039051186005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8551402835028632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20273797608567234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5631328383529595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3262220654657162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3597604766379066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09612922710424088, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8688646304769525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8534961552968794, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14251811084879662, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8274207669536766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6293034796078198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10298319444104607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5577059406966575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.524267884633908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7748328653435699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.055063823728946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3889065063492273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.171838772797933, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.434279348317221, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4072438317286615, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4508846446538115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2878438551491741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.160304785215819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3962974074376764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32863622730855113, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0950114420830457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.524267884633908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7748328653435699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8359509881381038, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.055063823728946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5065197955204565, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9394385602682569, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.04745196855096889, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832752133890874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20076842053648108, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.581349493328873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1923203703884937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4526292217735651, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.524267884633908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.414057436651019, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.055063823728946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.40372886367807914, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.171838772797933, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.33827476320287697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4072438317286615, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4508846446538115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5556148309628275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13989204117119458, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.064937118480399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9696990456694556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.39431872193346706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7875271077104156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05162745137883765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3380333727551821, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5754022377651093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.331664944577386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3839678703949803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5038247930074484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6866083833082366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3889065063492273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9802715095823065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7772162568018186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6090799102421784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.488930423595283, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6024609846704923, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04732963291965109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10231460702548839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8389070392570515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3046458463397341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47963355169398963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6222813321228733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6842878023897709, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3839678703949803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4305739356631039, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.39410280975661904, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2057883103500986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.157529330615147, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.961438828241078, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12091393299977582, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2944554931875603, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09627528298936583, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9645828782964441, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10231460702548839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8389070392570515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5237715377878764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.017446332507935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4150372462971207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47963355169398963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3839678703949803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6306004321654759, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.007948954824736534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3108325399383354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5637384441425617, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5603874388658712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8733313960783282, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7030677741849498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.650838526842523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07397133309976905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8820877735548436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.187076555896105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5663283687345184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2542914867413325, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.39999654940178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.035094836316373, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38354936244190874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.002997529136827437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.508433921252262, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.35422755261039185, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.109371525686318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.305734696084667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4543556005332552, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7364149652269993, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0863566520536845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4695046417525481, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.117176577520578, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879039051186005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2791865402133986, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1923203703884937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2709645842285942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5529021258166638, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09202843417024009, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7843812681487928, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.428259195544972, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.847363786691089, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.057254284598118, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8612752876027967, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879039051186005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3712961418359231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.231086405977663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.187076555896105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.9581078223926527, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4381997605873258, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.39999654940178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.035094836316373, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16429506637011093, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.508433921252262, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.35422755261039185, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.103223982542885, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.305734696084667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6562121472984215, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0173395225461053, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771056055304321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5911814171404326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9840213382955385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3262220654657162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3597604766379066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6911847259879472, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.32232458797885283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18870001000153885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6374709993594543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3483191079857955, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30925621047260865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7624937935465512, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8203593163575442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46242484950652746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29650475498952744, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9647200526654687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6900028378718734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18995713724308408, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.930906944233701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3597604766379066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22740140647695894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.984504698431558, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8986384221984105, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5754372524076966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.913378272610188, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34645705852984165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2544913644303186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28338334251711905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.799477731528863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3252539783381836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6103749801525014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5577059406966575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.331664944577386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0331171244832693, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0282747732890314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2137416758730137, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.153160090128458, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3393855025096495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3765230578223175, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2508240644047324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0041816025031778, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7682982375952205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7342677970188862, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35967800829440444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8937331384226845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2686368472605621, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5271340053319276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3262220654657162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16267197389736832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.109371525686318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2944554931875603, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30925621047260865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4540433116957767, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2409880262053188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.008751829395838295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9840213382955385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2534577648415726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2213410330461045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3262220654657162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3597604766379066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6019961006115784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38354936244190874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04675788260273698, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.35422755261039185, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.109371525686318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40815856416169305, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0173395225461053, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641215618292751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.710337783966202, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0621180989809524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.898724539172745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2389318531606635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.069184113573457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.029432969898050776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6819956566348577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18940516373067906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7572338901042603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1759166045029778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.920881744982984, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7793405708921344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4033454580924928, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07334855853836852, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771056055304321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09080626021900329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9647200526654687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4720996684104476, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15548532435739412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7458588888541096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.553400711103308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09996502091564685, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6374709993594543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2558445872540207, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7618992820873278, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08281413459239917, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7682982375952205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6293034796078198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.217731190548542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2686368472605621, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.524267884633908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8278267980029073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5358722576149413, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20763229805081052, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1476216878297629, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17203866053077493, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3311466486171498, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4072438317286615, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2944554931875603, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30925621047260865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4540433116957767, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641215618292751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1915805796558534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.160304785215819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20998223366433733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15448682743722253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10024534842920065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6103749801525014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6817487474244857, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.331664944577386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0879298716933974, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6019961006115784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28911011052931535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3889065063492273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.091412438002186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2942251524593, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8867307944552003, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.779126054660052, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6148734977418476, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3942399074645781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39394107001945255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.159234330283022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.043337001804432174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0730580222270467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2221558419555383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2680686704707616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2294787834044567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7322510423282472, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.053354535295430106, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4446693375767126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0959558117097528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5080558934623927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09627528298936583, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3317489264039195, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7682982375952205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5696462169312086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6667654714437642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9004145789650759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0515179550114824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3380333727551821, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.894642453011895, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5986309165307664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.525074858679695, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46454364719646135, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.13950826762506, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20811644357747638, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.594965194976564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6082778425096951, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4540433116957767, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.025081740067516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.479783891111067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3110592979676303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39452701541263013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.038079072851192844, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2031207563525392, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4345430605473252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.027232688709038194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734292733345009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0313745256657043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46491781064598203, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13989204117119458, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0515179550114824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45142048598305357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15548532435739412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3597604766379066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5038247930074484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.396226274300114, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22740140647695894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8688646304769525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9149791592951101, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.495330704286531, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19072417517513374, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3942399074645781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2544913644303186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7334986172817106, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5577059406966575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18940516373067906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3314416600412383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4345430605473252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2429407199352736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.785924964343712, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5704852759890078, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12383288176517737, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7101208652034081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41661438810756224, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9211438039644395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3469326367816526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6293034796078198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6956384082116701, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6097191630896945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3312628895542631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5577059406966575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7748328653435699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.055063823728946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1438057209544162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.171838772797933, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3545058995753294, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.592679286280739, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7793405708921344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6293034796078198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5577059406966575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.290331082636846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7748328653435699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.39999654940178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0620410044831732, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.171838772797933, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.434279348317221, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.109371525686318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4508846446538115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.007646445275939606, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0173395225461053, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04732963291965109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10231460702548839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6293034796078198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24740277133207483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47963355169398963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7748328653435699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3839678703949803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06379149287810626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08885418724627128, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9081150463114744, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.961438828241078, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3108325399383354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2944554931875603, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9645828782964441, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9320480244216207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879039051186005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8551402835028632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9840213382955385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0655226857823432, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22695520446591577, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5631328383529595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3262220654657162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08836006000596996, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.32232458797885283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4274299937781627, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.21061500709539022, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14251811084879662, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7172595606220407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3469326367816526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5411237647777047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6819956566348577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18940516373067906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3314416600412383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6866083833082366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2198052777859265, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.920881744982984, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4033454580924928, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6024609846704923, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7977627306587689, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6780125788352098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5922078168299414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12115551325392876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6908074754738717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4596957433078708, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2680686704707616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2294787834044567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20593398418135206, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4446693375767126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.264380876397519, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8464476226299573, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12201586772205411, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8019197118903432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6104285543110184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11353338949532116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4582916790508378, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6928262474177453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6061665375406076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7748328653435699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3597604766379066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3839512325630606, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2794264338405627, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22740140647695894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09996502091564685, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6374709993594543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4881816134843313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30925621047260865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.27723158071655707, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.665753030541635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3469326367816526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8354751355980827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9439199319819422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6285645750811002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31442053386128954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1933154241473986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2621082582572345, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.583607184506977, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.325878540258491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0313745256657043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5080558934623927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832752133890874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07334855853836852, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771056055304321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.69761075472382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8334054722150044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9647200526654687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.622799778391014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15548532435739412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3597604766379066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2620801625928486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34510228129344156, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5453710821052372, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09996502091564685, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1043642714026642, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8619812372970943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30925621047260865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47111426340311535, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3942399074645781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.266406018995187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7879840481886307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9155341012836091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3231970803245572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6842878023897709, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8124048742841828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3314416600412383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3393855025096495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7457665528118422, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2409880262053188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879039051186005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3712961418359231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9840213382955385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9339843279758862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.39999654940178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6019961006115784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4498996371700583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7928973230544365, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.508433921252262, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7478422285552564, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.305734696084667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40815856416169305, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0173395225461053, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641215618292751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43462350547422723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879039051186005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1083174777622262, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10024534842920065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6103749801525014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20273797608567234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6817487474244857, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.331664944577386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.507673787473212, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3889065063492273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9710868948917094, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2942251524593, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.305734696084667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.667154418083718, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14251811084879662, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5835807732619533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8203593163575442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3030571925593527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5107341953699636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8152495882001896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5138607730800482, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.930906944233701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8936622215390446, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.989697753635594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.018498307480096454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.32232458797885283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31255914032057036, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9332952375236852, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4266030472405773, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6004286532793331, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05146367002394503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24686247557556362, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5132422858554433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7556379704036753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.40741506213127654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3202518337969256, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8589379359905089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8423104044173659, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7793405708921344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.093059362201884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0439018715614652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3469326367816526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3680994235787156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5132422858554433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5575333098003968, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5577059406966575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013082171744522975, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9554683415549812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9680021898917938, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05888746121869509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9123596181979208, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0313745256657043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8444790407428133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9647200526654687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8667501886873974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.77495802841203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15548532435739412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1040527928270683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6618824206418685, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7622608497718855, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22740140647695894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09996502091564685, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.495330704286531, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30925621047260865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04732963291965109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10231460702548839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.744735249409776, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04641079518196843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2686368472605621, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7153348171541793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.028912182203296163, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.178783148835677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.006707340729567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17530083550252168, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.961438828241078, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06239803090055235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.629066875370738, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3602759708356277, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1498482579524663, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8111458194108605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6841644286201469, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3712961418359231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3828655115082493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.187076555896105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.290331082636846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3262220654657162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.39999654940178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5213436835103902, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38354936244190874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04576346794010869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.508433921252262, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7238789823127904, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.109371525686318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5191303423458098, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40815856416169305, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0173395225461053, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771056055304321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.575953255992977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1696385012328845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29316774719599614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.292884788181245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.131588521299903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24505291673996243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5960193256736214, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15548532435739412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7209539883372285, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2904358360737399, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08289393133425366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22740140647695894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6193856767157878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6374709993594543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4109796426080754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30925621047260865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771056055304321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3469326367816526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5718291737950458, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04140385017621406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3874022467540499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15548532435739412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6519472314392998, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3688298592211978, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09996502091564685, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1226566042617021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2069147650782808, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6024609846704923, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5835807732619533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5026592336387312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879039051186005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9169332289163873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9840213382955385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3924208257830053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5138607730800482, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7288487833176207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.28518038653981376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8255767135143701, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6782027949335232, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38354936244190874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.32232458797885283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49974663391955926, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.31687862139327666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6927274467137086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.305734696084667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30925621047260865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21165972129269495, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6293034796078198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15232534126687758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4896460241007429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5461188750124246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7845376612230438, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2294787834044567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2621082582572345, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3889065063492273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8688646304769525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.904972006713321, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.31654355154870983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.570719171649166, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9320480244216207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0621180989809524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4531759647394751, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6325361299620655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7089848717940379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5631328383529595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18940516373067906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15793671470133075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.920881744982984, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4033454580924928, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6490534982631727, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4468533772571243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7083135749937866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1450462315344005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6819956566348577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8246738674683065, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5972826964170816, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38354936244190874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08918870540219385, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.159695739195675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5461384427000013, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.305734696084667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40815856416169305, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0173395225461053, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2409880262053188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6361373929362117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3554830731164549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3718487964653736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3839678703949803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5936678614637778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5758517274845634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3889065063492273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8688646304769525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6090799102421784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5062091586019966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0903838095463232, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771056055304321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10231460702548839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6315345311173326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1402907356646158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9647200526654687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.619923401317826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5254393839732152, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3597604766379066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6119561209465088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3108325399383354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7773118408122539, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5721183992431091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.016158934872615383, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641215618292751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1618918106931546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5729435690951201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6103749801525014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20273797608567234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5631328383529595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3262220654657162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7752803579994054, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.40372886367807914, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0192629539012876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.305734696084667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.667154418083718, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6024609846704923, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6293034796078198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7379917120143729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5577059406966575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.524267884633908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18940516373067906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.055063823728946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2833736895569203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3889065063492273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.171838772797933, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.920881744982984, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2359824616581863, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4031331940702239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 10068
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2239671190882255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.48195743718268247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2544913644303186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2749263267381785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15846957753445146, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.750057742729157, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41181710432035185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33195648689632423, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3314416600412383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.015435739868570386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6593457145774249, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.920881744982984, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4033454580924928, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3229052709115092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6599426144540652, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.084911988281718, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879039051186005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3712961418359231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9566398512887626, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.187076555896105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.290331082636846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3262220654657162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.39999654940178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.035094836316373, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6628579619807592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.045899381380720194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.508433921252262, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4699962370258835, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.109371525686318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.305734696084667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40815856416169305, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0173395225461053, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641215618292751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3469326367816526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5575333098003968, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.029432969898050776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013082171744522975, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14664378560057179, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4320756311289635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3265938031572648, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0313745256657043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7793405708921344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.093059362201884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07334855853836852, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1240351762003042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8203593163575442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5312169021109397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3772546469016339, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2813815588308286, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6900028378718734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.029432969898050776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0806565790562751, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8973147791252463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6019961006115784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9752265863134373, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16735781940759042, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5470558907952037, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7025140260535532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9332952375236852, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.645650527392256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832752133890874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.913378272610188, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.025081740067516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3296118250972961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9353382423723495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6061665375406076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6817137747432498, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6588870007300571, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4345430605473252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734292733345009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3393855025096495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6323568433028397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7682982375952205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8389070392570515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6667654714437642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2686368472605621, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5271340053319276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8278267980029073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9824982826409607, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06379149287810626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38354936244190874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23262914120984285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.961438828241078, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6425649863757762, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2944554931875603, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8251170659911082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.111173039908755, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6901305226264909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10231460702548839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7424946705324442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12576914099319525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7308956942383744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9280686395355441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20273797608567234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5631328383529595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3839678703949803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06379149287810626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.29366978378783304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23262914120984285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02298976720463354, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.961438828241078, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.305734696084667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3602759708356277, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9946338055598554, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3942399074645781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.246821820815613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03370013797953539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3046458463397341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9840213382955385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3391200869907816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3231970803245572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3262220654657162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.39999654940178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7028672389322408, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38354936244190874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41367724000425254, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9960025070217106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20767791697030735, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771056055304321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14111288853905807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9647200526654687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6900028378718734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5845270046836465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.930906944233701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3597604766379066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.03571519146846738, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22740140647695894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09996502091564685, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6374709993594543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4266030472405773, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2379718574493968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0621180989809524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.013491723326136018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8767986386784339, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6819956566348577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18940516373067906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.978440406803498, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6019961006115784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3889065063492273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.920881744982984, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06548608609866902, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09307974056018442, enabled: true}
  - id: 10078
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
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0914057916721982, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.891649391830575, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2424001634136916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7540902155462911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8124048742841828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6694199620283041, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9702054267105387, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.67801503432283, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05518890056099707, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.025081740067516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2544913644303186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5132422858554433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6061665375406076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5577059406966575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.999605271202129, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5869903172415573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4345430605473252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.634703918135314, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3393855025096495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0438782695094482, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2409880262053188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3554830731164549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1861055517069277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.028926717299464666, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3597604766379066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6019961006115784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04840139284698464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9450515277178269, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8688646304769525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27153681131505214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7682982375952205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6578724537567137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.217731190548542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2686368472605621, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5271340053319276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8278267980029073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3597604766379066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1374136821571335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08154537556677255, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10815290545674316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11440663648799675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6374709993594543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.495330704286531, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.020025067166932642, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1344753921612991, enabled: true}
  - id: 10082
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3942399074645781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0621180989809524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7299225405437397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1669582530856157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6819956566348577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18940516373067906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8628187413477275, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2576043661950558, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7487795605520324, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4774323908658674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8129235541986928, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0011220894234816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7650067521245774, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4033454580924928, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.39204375254368035, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7624937935465512, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8203593163575442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5107341953699636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9592714231514399, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.029432969898050776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.930906944233701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8973147791252463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6019961006115784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.018498307480096454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.034396115183737974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31255914032057036, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9332952375236852, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4266030472405773, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.913378272610188, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771056055304321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5804762475207097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9647200526654687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0730580222270467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6842878023897709, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3597604766379066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15365005418818867, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.495330704286531, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09627528298936583, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7030677741849498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3942399074645781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0621180989809524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4468114715893317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3712961418359231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9358905753064939, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.948418130886081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.46708559022743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3288966997842101, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.39999654940178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49728514161254156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38354936244190874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10026282865142908, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.920881744982984, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4802262020081116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5422951459705583, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0056438460005834, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2409880262053188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7682982375952205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3554830731164549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6667654714437642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.217731190548542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2686368472605621, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3597604766379066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5986309165307664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9107459734434982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5688100759756474, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2944554931875603, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7624937935465512, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.51147942030666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3712961418359231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9840213382955385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34195716669845705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1275801888473119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.930906944233701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8973147791252463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.035094836316373, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6607811566869184, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.508433921252262, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.109371525686318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9050221391222304, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40815856416169305, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.653062511592562, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7030677741849498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879039051186005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7502567509998853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9839528249972465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.187076555896105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.290331082636846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4546066053870318, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.444796393700583, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5607270587794893, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38354936244190874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.508433921252262, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8449136671529087, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.109371525686318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.305734696084667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40815856416169305, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0173395225461053, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8465513628571333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9234971516723383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879039051186005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.347076976279349, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5926796701309047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8255767135143701, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5038247930074484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3374949392831288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8327400764932607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.109371525686318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6302564432472328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26290097014174973, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9320480244216207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27726148913332493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.014488767653284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20273797608567234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3597604766379066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6019961006115784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20663247867099435, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.507522934121266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.15605962355877612, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0230541939625042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8203593163575442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2518844217947332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9647200526654687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.930906944233701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15548532435739412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8973147791252463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6019961006115784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1644885170651424, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16735781940759042, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7262905392768904, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09996502091564685, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9332952375236852, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30925621047260865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.913378272610188, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26200305769226606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6293034796078198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4763335443974026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5577059406966575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.524267884633908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3894038327804146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.055063823728946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3889065063492273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.171838772797933, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.434279348317221, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4072438317286615, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2232262160052922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43365247526252215, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2409880262053188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7845167654880029, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3046458463397341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15106300865942224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0730580222270467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3231970803245572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1636460615378175, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6019961006115784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7928973230544365, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0995186332366003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36672544784760486, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2409880262053188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.010548169840117083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5354228197810607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8514936821959891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47337456296327873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8973147791252463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6019961006115784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.010228650704655428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2939402247674659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31255914032057036, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.227596427255147, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6804285406014312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14182761968094226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6156552986225328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2002082511556873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20273797608567234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5631328383529595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.040480501274102076, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.401515717754601, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.434279348317221, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5294852728440792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.305734696084667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1240351762003042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.160304785215819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3962974074376764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4330530602639926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6819956566348577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2680686704707616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5752166634438861, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2882921889139697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.74514031819567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8326423476470006, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1350732526136107, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832752133890874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.39587102425150744, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21373516506713894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3554830731164549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2030719235959966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.465085793855348, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3597604766379066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6019961006115784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7928973230544365, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9252501688471801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.920881744982984, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641215618292751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6584763043852881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8203593163575442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20998223366433733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05576730255189666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5107341953699636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.484037595909491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.029432969898050776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.978363154648269, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.331664944577386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8973147791252463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19699716427582692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3889065063492273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6991793213264416, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0889257487151175, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9332952375236852, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0608564365481112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.525685219837268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.913378272610188, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08238141542582339, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6061665375406076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5577059406966575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0110184462984317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0313745256657043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7793405708921344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
species:
  - id: 31
    best_fitness: 0.29604008479087407
    last_improved: 82
    created: 16
    members: [10000, 10001, 10002, 10003, 10005, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10019, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10035, 10036, 10037, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10048, 10049, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10059, 10060, 10061, 10062, 10063, 10064, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10085, 10086, 10087, 10088, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9942
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.771056055304321, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.2491897436237347, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.3252539783381836, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6061665375406076, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3262220654657162, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.035098732903278, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.4345430605473252, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.03447735197370433, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.18870001000153885, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.109371525686318, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.12928033796712587, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 202
    best_fitness: 3.2292388608481846e-32
    last_improved: 96
    created: 95
    members: [10004, 10047, 10050, 10084]
    representative:
      id: 9950
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.771056055304321, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.08765424241285524, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.10772894813406075, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.41834819229512815, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5720937576228435, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6819956566348577, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6842878023897709, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.07217686662255363, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6445310259534407, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.3589612701396585, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.30925621047260865, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5267948345317617, enabled: true}
  - id: 203
    best_fitness: 0
    last_improved: 95
    created: 95
    members: [10006, 10038]
    representative:
      id: 9924
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.32659929176595015, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.10231460702548839, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8015958954579061, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8295128829043583, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.9311632523392592, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.2620275111424277, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.19799108045417074, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0084681475600168, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0979693396814834, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.2095693205476965, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6059553785405292, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6082778425096951, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 205
    best_fitness: 0
    last_improved: 95
    created: 95
    members: [10018, 10020, 10034]
    representative:
      id: 9920
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.641215618292751, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3469326367816526, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.09225588590502332, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.91039651127741, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.1923203703884937, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5832949798735947, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.029432969898050776, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.331664944577386, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.7436814515479, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9790723021605061, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7384216812593645, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.23262914120984285, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.698757404336292, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.0313745256657043, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7793405708921344, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.25488818214220244, enabled: true}
  - id: 216
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10058, 10065]
    representative:
      id: 10058
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.771056055304321, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.575953255992977, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.1696385012328845, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.29316774719599614, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.292884788181245, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -4.131588521299903, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.24505291673996243, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5960193256736214, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.15548532435739412, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7209539883372285, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.2904358360737399, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.08289393133425366, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.22740140647695894, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6193856767157878, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6374709993594543, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4109796426080754, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.30925621047260865, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 217
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10089]
    representative:
      id: 10089
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8465513628571333, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9234971516723383, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.2879039051186005, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.347076976279349, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5926796701309047, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.8255767135143701, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5038247930074484, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.3374949392831288, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.8327400764932607, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.109371525686318, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6302564432472328, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.26290097014174973, enabled: true}
champion:
  fitness: 0.29604008479087407
  generation: 82
  genome:
    id: 8202
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34645705852984165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2544913644303186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3252539783381836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6061665375406076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5577059406966575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7748328653435699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4345430605473252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734292733345009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3393855025096495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
history:
  - [0, 3.2843672054578434e-239, 3.2843672054578436e-241, 0, 0, 59, 3, 6, 20, 0]
  - [1, 3.0587607700795415e-37, 3.058760770079542e-39, 3.043428539343714e-38, 0, 199, 5, 6, 20, 0]
  - [2, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.129288377512456e-17, 0, 264, 6, 6, 20, 0]
  - [3, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.129288377512456e-17, 0, 334, 5, 6, 20, 0]
  - [4, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 400, 6, 6, 20, 0]
  - [5, 0.0013124857623682137, 1.312520785513932e-05, 0.00013059064934067163, 0, 537, 8, 6, 20, 0]
  - [6, 0.0013124857623682137, 1.312485762368214e-05, 0.00013059068449376764, 0, 600, 3, 6, 20, 0]
  - [7, 0.0013124857623682137, 1.312485762519761e-05, 0.00013059068449361544, 0, 700, 1, 6, 20, 0]
  - [8, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 800, 2, 6, 20, 0]
  - [9, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 900, 5, 6, 20, 0]
  - [10, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 1000, 3, 6, 20, 0]
  - [11, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 1100, 6, 6, 20, 0]
  - [12, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 1200, 9, 6, 20, 0]
  - [13, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 1300, 2, 6, 20.01, 0.01]
  - [14, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 1400, 4, 6, 20.01, 0.01]
  - [15, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 1500, 4, 6, 20, 0]
  - [16, 0.0013124857623682137, 1.3124857623699012e-05, 0.00013059068449376588, 0, 1600, 8, 6, 20, 0]
  - [17, 0.0013124857623682137, 1.3124857623699012e-05, 0.00013059068449376588, 0, 1700, 7, 6, 20, 0]
  - [18, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 1800, 2, 6, 20, 0]
  - [19, 0.0013124857623682137, 2.6249715247364275e-05, 0.0001837480067315497, 0, 1900, 9, 6, 20, 0]
  - [20, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 2000, 8, 6, 20.01, 0.01]
  - [21, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 2100, 5, 6, 20, 0]
  - [22, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 2200, 5, 6, 20, 0]
  - [23, 0.0419987555707784, 0.00043311241333146615, 0.004179544774388985, 0, 2361, 4, 6, 20, 0]
  - [24, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 2400, 8, 6, 20, 0]
  - [25, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 2500, 7, 6, 20, 0]
  - [26, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 2600, 6, 6, 20, 0]
  - [27, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 2700, 3, 6, 20, 0]
  - [28, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 2800, 5, 6, 20, 0]
  - [29, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 2900, 5, 6, 20, 0]
  - [30, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 3000, 4, 6, 20, 0]
  - [31, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 3100, 7, 6, 20.01, 0.01]
  - [32, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 3200, 11, 6, 20, 0]
  - [33, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 3300, 8, 6, 20, 0]
  - [34, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 3400, 9, 6, 20, 0]
  - [35, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 3500, 6, 6, 20, 0]
  - [36, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 3600, 6, 6, 20.01, 0.01]
  - [37, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 3700, 2, 6, 20, 0]
  - [38, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 3800, 6, 6, 20, 0]
  - [39, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 3900, 8, 6, 20, 0]
  - [40, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 4000, 8, 6, 20, 0]
  - [41, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 4100, 2, 6, 20, 0]
  - [42, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 4200, 6, 6, 20, 0]
  - [43, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 4300, 4, 6, 20, 0]
  - [44, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 4400, 5, 6, 20, 0]
  - [45, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 4500, 4, 6, 20, 0]
  - [46, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 4600, 7, 6, 20, 0]
  - [47, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 4700, 8, 6, 20, 0]
  - [48, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 4800, 5, 6, 20, 0]
  - [49, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 4900, 8, 6, 20, 0]
  - [50, 0.0419987555707784, 0.0004199878808222296, 0.004178823384029637, 0, 5000, 10, 6, 20.01, 0.01]
  - [51, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 5100, 10, 6, 20, 0]
  - [52, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 5200, 11, 6, 20, 0]
  - [53, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 5300, 8, 6, 20.01, 0.01]
  - [54, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 5400, 7, 6, 20, 0]
  - [55, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 5500, 10, 6, 20, 0]
  - [56, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 5600, 7, 6, 20, 0]
  - [57, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 5700, 5, 6, 20, 0]
  - [58, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 5800, 6, 6, 20, 0]
  - [59, 0.0419987555707784, 0.000839975111415568, 0.005879825779908979, 0, 5900, 9, 6, 20, 0]
  - [60, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 6000, 7, 6, 20, 0]
  - [61, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 6100, 3, 6, 20, 0]
  - [62, 0.0419987555707784, 0.000839975111415568, 0.005879825779908979, 0, 6200, 2, 6, 20, 0]
  - [63, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 6300, 4, 6, 20, 0]
  - [64, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 6400, 8, 6, 20, 0]
  - [65, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 6500, 8, 6, 20, 0]
  - [66, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 6600, 2, 6, 20, 0]
  - [67, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 6700, 5, 6, 20, 0]
  - [68, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 6800, 6, 6, 20.01, 0.01]
  - [69, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 6900, 8, 6, 20, 0]
  - [70, 0.045903732349181395, 0.0008790248791995981, 0.006159366557734714, 0, 7096, 12, 6, 20, 0]
  - [71, 0.045903732349181395, 0.00045903732349181393, 0.004567363700374037, 0, 7100, 9, 6, 20, 0]
  - [72, 0.045903732349181395, 0.00045903732349181393, 0.004567363700374037, 0, 7200, 6, 6, 20, 0]
  - [73, 0.045903732349181395, 0.00045903732349181393, 0.004567363700374037, 0, 7300, 9, 6, 20, 0]
  - [74, 0.045903732349181395, 0.00045903732349181393, 0.004567363700374037, 0, 7400, 2, 6, 20.01, 0.01]
  - [75, 0.045903732349181395, 0.00045903732349181393, 0.004567363700374037, 0, 7500, 5, 6, 20.01, 0.01]
  - [76, 0.045903732349181395, 0.00045903732349181393, 0.004567363700374037, 0, 7600, 8, 6, 20, 0]
  - [77, 0.045903732349181395, 0.00045903732349181393, 0.004567363700374037, 0, 7700, 6, 6, 20, 0]
  - [78, 0.045903732349181395, 0.00045903732349181393, 0.004567363700374037, 0, 7800, 6, 6, 20, 0]
  - [79, 0.045903732349181395, 0.00045903732349186164, 0.004567363700374027, 0, 7900, 7, 6, 20, 0]
  - [80, 0.045903732349181395, 0.00045903732349181393, 0.004567363700374037, 0, 8000, 7, 6, 20.01, 0.01]
  - [81, 0.045903732349181395, 0.00045903732349181393, 0.004567363700374037, 0, 8100, 4, 6, 20, 0]
  - [82, 0.29604008479087407, 0.0034194381714005547, 0.02976199400338794, 0, 8202, 2, 6, 20, 0]
  - [83, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 8300, 4, 6, 20, 0]
  - [84, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 8400, 2, 6, 20, 0]
  - [85, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 8500, 4, 6, 20, 0]
  - [86, 0.29604008479087407, 0.002960401088860531, 0.02945561650047344, 0, 8600, 10, 6, 20, 0]
  - [87, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 8700, 6, 6, 20, 0]
  - [88, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 8800, 8, 6, 20, 0]
  - [89, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 8900, 6, 6, 20, 0]
  - [90, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 9000, 7, 6, 20, 0]
  - [91, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 9100, 6, 6, 20, 0]
  - [92, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 9200, 7, 6, 20, 0]
  - [93, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 9300, 3, 6, 20, 0]
  - [94, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 9400, 1, 6, 20, 0]
  - [95, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 9500, 6, 6, 20, 0]
  - [96, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 9600, 9, 6, 20, 0]
  - [97, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 9700, 7, 6, 20, 0]
  - [98, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 9800, 9, 6, 20, 0]
  - [99, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 9900, 5, 6, 20, 0]
# checksum fnv1a64 bcfe625c912ad0f5
