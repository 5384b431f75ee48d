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

rng: 7002818880121623450 534088985758285387 2349577634601347292 10443375735002660519 10231575942167157147 7251189873403678397 8775584953796023380 423122890471125795 13736366673452015748 4143304860050572056 13737255397829734332 11999107613357905457 3364192705891561217 3198257442676293587 13081970259185390082 13561936473689435371 12405826791919879639 6202093048039800792 9589077585421954899 5378391027038168466 5177040040632872416 10302686526336412904 16626342338056255855 12944025968781228061 11020845804906002688 4483396378610241144 4465933225464841362 3470248342895498300 16475864169590213041 13079800396509073352 9825553430977681026 17912781995234810965 5106453355203524380 2397033294763227360 11589990229780535563 2606624017967586051 4726617451670693234 9391177391128958120 16515309806979255093 4748539347027861101 4835558160540401982 179988133349716378 10804856626215976064 509699494197440578 16920647532451298368 7759586861775899465 3481097929196310583 5871273239733490517 5410306397383803646 13775385861478470041 90018896109101944 12330646944497771245 8846260831146265094 14442336643473848953 6747852957124927619 17845604635602151107 6078023941792402815 2027195195667055008 10576340633018841724 17191762397927135703 6095933226369247779 10697310590320806241 1709102075709737138 3992630194139654167 18028706508008110238 14613587154957910712 1331588687984469597 865442039541398305 7121137701598458792 2135361581915968430 18327819070630457065 17729085973738333351 13426074041095238956 1528455714212207186 5000365368103278516 16354389161705087162 9015672743228087107 11194813094015406378 4763193543581664437 12315769776431267074 112561924789023664 12586323287454859261 15672299901112943381 8050018785439027575 2986117766689651507 17685029896690741731 15787228938130329593 10299419473224662628 4071289995641345563 12812465707816564534 10674294272968693191 15444418316040752798 11846419662114684050 4434575731789496229 10037398099285776229 9805040012718383888 14449384564411588769 10809122553834655837 10900591318579430333 995537964556870045 2425957142174994786 13204004283660830237 14239795069832193891 686829511024205429 7536047119819958569 11406697082870609160 17842654961226127469 284006850754933522 11379809318150120825 380229277698308712 11436102302036039227 17703389558896956578 6369285803749249442 18071655511379568173 14035243219075739181 16100179136290579000 5883476938275375988 16777803137462130763 2109403881428436068 13228708737545712128 7428004639035357499 14815349093599417276 3961311492905290531 16656487671232811200 4431384405329222005 14186351451582453728 7698526012913913508 13958783035347817673 13691641261311968604 10624928169630718286 13911499830031312038 9425570440369831092 1122655174922129008 2115903442377829835 13663943041579122022 3178830376303934113 760119443496933347 13588796747282159181 791942383850384337 11131082119083859458 2187545765170099118 3694112583055847228 7328548687778638722 12156961166499793916 1556735892091998309 1316344763767939697 10870045723056415981 7737434485081039615 3668086162711281803 2553991513419946031 6063213709869993439 14465634000475585883 6162669375814088257 426671013321087375 13131447376197096796 14245169402675087323 15385187577718690406 15997462523004902045 563274805409064990 14974948705019093066 3374427170689301999 16593888583018615381 7930689939897731131 16313687396049438289 5286724992815071593 14977349454250790353 5507580070683767018 15123028591488003905 4194637637321633885 8583465669200597101 11189922941567657514 4838860354995288994 8748195936444181660 773975498893436823 13413497396366789083 11787553691911673797 17995473408107111973 2286896592571681312 2383634812168164316 1639569271445943273 6256334191478367186 4095340935010883993 15278011072618531521 4487324890723539362 328490452312580452 1671362514621723499 10758276962157555089 2300181799338636084 8582729632734105095 16824743575238806028 11504072080919324020 265782294402586314 15476465798220410055 15701532627879929065 17120225310525738898 8738587590415202303 6425533751177810684 14481314504297674291 7432032023014972618 7109455090255671782 10627677902062980852 10115269937049975370 16796145245399013936 1169576982499998249 2462485143455479736 16025259090805045588 14975125959854448720 14972380637834119722 6024358553931002619 4679499230322059704 6670583640181706984 11284787568482222759 8272580853391808039 4366417217224574121 16440763534934922181 3921073329109779493 13959218031604101328 6855614685906928586 10388549029572025428 7891700209703719355 7827603251066527737 13966229128892872957 12994647602341502091 7199389914789262555 12179402752276795131 8132447015492672095 11762892087661814429 6005941971510846250 11524984031636223607 608941939992402032 10468406755593656373 9724020087228068049 2353015048201653909 13602032440774872828 7247122938137356910 7117053472388870152 1045716146305991536 1320871346316430637 10213516256087213767 8127023511532541388 14627229799005780157 4134406921066682884 14361892214095289442 12359379584704384585 14547282272548275743 9281666673110492246 842812520498141452 15823667998550074809 11493926755020659998 8240812040543672423 693336977382991294 14214637166525637527 12046225777400556741 5145357218676535644 14555154508305094219 6835929692583527943 216010776597159466 297877428410449226 12041117795245272831 17828149796894175182 2547674353838460837 2090611986640737351 3733311437190757819 12722358487316843181 4374890193060213779 7300769843165796799 8407884069703662812 11669629434823397120 14887279889756612443 8248009264159828588 14842704617598291462 4498457862626966337 1157383317419821480 3852487809573753394 6903951447224418060 2178448457804949950 14318232931366030230 6356521410703049635 12630652304629167564 13451203016561324092 4066562651283618519 17389650341920851776 11355954117200470539 6115173880347750421 13928532547526258130 15137830884903474971 13876847298541090690 8985255795854713274 14083893837562958639 3247553488126763960 3506167750898448604 15548962651990574803 4673583678754510093 10449019929381114558 8355886545470856621 4508410950497461579 1970111824504713548 2689016033933072546 15709173505890720107 4522058044965833714 13118498284917804937 6838244976194284908 7740354715530290835 6986731935273086775 2623013912315674859 7171551495708775337 7511696519799457386 13049048785350126001 9729231572909082696 3846700212269225495 10183546221178137850 14289352359924493846 184
next_genome_id: 10100
next_species_id: 146
threshold: 6
innovations:
  next_node: 10
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [9, 7, 21]]
  splits: [[4, 7, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5343223588724753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3724985024706817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6459787271664668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.970551070304301, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8086610059143464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6626462453170048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1337064062869613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.58350247592603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5035442977935641, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9846105661742572, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1861571327385616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.056755210745977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2884384421451186, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7731374712331958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15229938491259448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9166922875928472, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.000716887062026, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25152868503473924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.3361212443380444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4130996943565399, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5343223588724753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7047487436814885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7170413033256078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03156543825886815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8086610059143464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7703118391832859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6219625164064724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.58350247592603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7098579466649539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.030285054316402, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1861571327385616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6974057319231388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.14216017991085061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.2265683038238375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15229938491259448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9166922875928472, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8660991689886888, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25152868503473924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0872110968305218, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1338204006054058, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5343223588724753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8012438940602346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6459787271664668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.291961827666535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6085533586999969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0676914692260253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1337064062869613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.58350247592603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4316264681135696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6418490082630384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1861571327385616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5223157181688014, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2884384421451186, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.928442260381983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15229938491259448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9166922875928472, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.38171284159626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25152868503473924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.545507410741368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.34070523222899673, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5343223588724753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8012438940602346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6459787271664668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2083158636212779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9275852766619698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0676914692260253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1337064062869613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9050285716189435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.673694657204572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6745264502868622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1861571327385616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5223157181688014, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.823683581706751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1107612622397163, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15229938491259448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.6634079268014985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1013581313655076, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25152868503473924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.3361212443380444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4363956964259027, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3439904112065144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9244589429001271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2349393658160338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6285223965223491, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9275852766619698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7703118391832859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1337064062869613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9050285716189435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15586335653386818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6418490082630384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1861571327385616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5223157181688014, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2884384421451186, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1107612622397163, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15229938491259448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.830619780056281, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.672211849553682, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25152868503473924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.3361212443380444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8773677570156706, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5343223588724753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8012438940602346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6459787271664668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.970551070304301, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9935071351334228, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7703118391832859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6219625164064724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.568238520749015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15586335653386818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6418490082630384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2402580076877254, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5223157181688014, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5424371748916279, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7731374712331958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15229938491259448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.91681424800578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9112696047657186, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25152868503473924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0872110968305218, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.016848079001067662, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5343223588724753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9244589429001271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5310801757701948, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2083158636212779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10385373848580337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6626462453170048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03973550441417356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.58350247592603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6537482396493886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3894610450694147, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1861571327385616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7567190657994651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49119962935928474, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7731374712331958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15229938491259448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9166922875928472, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.000716887062026, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25152868503473924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45562940810340374, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4130996943565399, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5118669358984163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2194124533685612, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.591388570041731, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5079659489024235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6543990357492904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7859033968760537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9228347484748509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4899440068249006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24010077067387042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9737633841589621, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8817586602177817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4271054411093659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1255451670586951, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5623422951728805, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.815652373376828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8726155270213626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.112275240179327, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.540647743214315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.011698971646487, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7448932140567943, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5118669358984163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3026390299034917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8490395993593998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13216626167366496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6543990357492904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5711601160365628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.754540518928282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07699967213579595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24010077067387042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9737633841589621, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8817586602177817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4271054411093659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8730861171881552, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5623422951728805, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.815652373376828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8726155270213626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.836779377227387, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4529125016855148, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1050773710612596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1230403114648515, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5118669358984163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2194124533685612, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.956910363434614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09080618090675152, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6543990357492904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7859033968760537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9228347484748509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4899440068249006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24010077067387042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9610971718620505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8817586602177817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4271054411093659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1255451670586951, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5623422951728805, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.815652373376828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7533506549613878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3034961471937987, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.540647743214315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.80792249990529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7448932140567943, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5118669358984163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5344267764784956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.618826248884178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5079659489024235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6543990357492904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7859033968760537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9228347484748509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4899440068249006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24010077067387042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8223629378062753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8817586602177817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4271054411093659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1255451670586951, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5623422951728805, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7857881290648288, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8726155270213626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.112275240179327, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.540647743214315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.9258710013694786, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7448932140567943, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5534375235290665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3026390299034917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.591388570041731, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5871266991826921, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6543990357492904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7859033968760537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9228347484748509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4899440068249006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24010077067387042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9737633841589621, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8817586602177817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4271054411093659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.019846777936580295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5623422951728805, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.815652373376828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8726155270213626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.222027169224761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7295774058238416, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.011698971646487, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7448932140567943, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5118669358984163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44670957101944264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.591388570041731, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5079659489024235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6543990357492904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7859033968760537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.534122803826794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4899440068249006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24010077067387042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9737633841589621, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8817586602177817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4271054411093659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8730861171881552, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5623422951728805, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1977023369502815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8726155270213626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.836779377227387, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.540647743214315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8370986832718206, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7448932140567943, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5118669358984163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2553790072002646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.591388570041731, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5079659489024235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6543990357492904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7859033968760537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9228347484748509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4899440068249006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24010077067387042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9737633841589621, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8817586602177817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4271054411093659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1255451670586951, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5623422951728805, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.815652373376828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8726155270213626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0620148078710585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.540647743214315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.011698971646487, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7448932140567943, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5118669358984163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3026390299034917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8490395993593998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5079659489024235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6543990357492904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7859033968760537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8468506507117486, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9755463667964914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24010077067387042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9737633841589621, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8817586602177817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4271054411093659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9802360036783058, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5623422951728805, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.302575947292349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8726155270213626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.252343192112354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.016468680075177378, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.012501726931434254, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1240465010436846, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3700271933249857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7246398863709411, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1981692939377098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.329437849256857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.419436361508065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28821897671561825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5399187180702942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.253809232373011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.028003781256217393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5926916894249402, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5850013418448087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1417789679754777, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1618271435914314, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1736326381370956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7633365893476267, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7666557734411295, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.713097275365309, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3218816543470395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8993293130732813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.796155195555027, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3700271933249857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2158858006279365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1981692939377098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.329437849256857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5203265167430322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28821897671561825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5399187180702942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5780054875597866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.028003781256217393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0153401394381782, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5850013418448087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1417789679754777, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1618271435914314, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1736326381370956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8001812664516827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6601178921990374, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.713097275365309, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3419205890849686, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8993293130732813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.796155195555027, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3700271933249857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7246398863709411, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1981692939377098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.329437849256857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.577344839163656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28821897671561825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.415897260290896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6348271846625463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04983904496232366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5926916894249402, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5850013418448087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1417789679754777, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1618271435914314, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5100222705397495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.77110563767131, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7666557734411295, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.713097275365309, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3218816543470395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8993293130732813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.796155195555027, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3700271933249857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7246398863709411, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1981692939377098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.329437849256857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9230917084899568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28821897671561825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5399187180702942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2714817313502732, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.028003781256217393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5926916894249402, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5850013418448087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8174720098693369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1618271435914314, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1736326381370956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7633365893476267, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.322968649947985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.713097275365309, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3218816543470395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8993293130732813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.796155195555027, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3700271933249857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7246398863709411, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1981692939377098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.902971465698355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.419436361508065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28821897671561825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5399187180702942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.253809232373011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.028003781256217393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4137673015674377, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5850013418448087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3065910931798441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4798089714013973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1736326381370956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7633365893476267, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7666557734411295, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.713097275365309, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3218816543470395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8993293130732813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.796155195555027, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3700271933249857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7246398863709411, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8304118256906148, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.329437849256857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.419436361508065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28821897671561825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3796866343176022, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.253809232373011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.028003781256217393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5926916894249402, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1964126836804247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0514011568153785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0311394879535944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1736326381370956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7633365893476267, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7666557734411295, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.713097275365309, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3563534483623705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8297803489244747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.796155195555027, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3700271933249857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7246398863709411, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1981692939377098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.244496130004473, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.419436361508065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28821897671561825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.049778497375925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.253809232373011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.028003781256217393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5926916894249402, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5850013418448087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1417789679754777, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1618271435914314, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1736326381370956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7633365893476267, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7666557734411295, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.713097275365309, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7600308702695058, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8993293130732813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.796155195555027, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7191903362431815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4487948249690832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1981692939377098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9107930775909683, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5203265167430322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28821897671561825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05901331142208677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6348271846625463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.028003781256217393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0153401394381782, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.833739940310186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1417789679754777, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6329356695200827, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1736326381370956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7633365893476267, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7666557734411295, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4908316094050074, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3218816543470395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9905249971153284, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.796155195555027, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3700271933249857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4487948249690832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.013986159833907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.329437849256857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.079522536443986, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28821897671561825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5399187180702942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6348271846625463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.028003781256217393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0153401394381782, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5850013418448087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1417789679754777, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1618271435914314, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.903644796406972, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7633365893476267, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7666557734411295, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.713097275365309, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8934548030612469, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1312651272446281, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.650407770313031, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3700271933249857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4487948249690832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.457479695914389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.329437849256857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3720356232468771, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28821897671561825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5399187180702942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4210149965121798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.028003781256217393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3334474561550278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5850013418448087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1417789679754777, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1618271435914314, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1736326381370956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6667618286361119, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2071764622323164, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.713097275365309, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.689071840566251, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.091133275911817, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.796155195555027, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1289163514960183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7246398863709411, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7887989686437868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5594605552395226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.419436361508065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9868062139910522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5399187180702942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06991360091292004, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.028003781256217393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5926916894249402, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04682348787326174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8107341576654297, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1618271435914314, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1736326381370956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7633365893476267, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7666557734411295, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.713097275365309, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3218816543470395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8993293130732813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4517946671854065, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3098703912379475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12833448995580107, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.166289363584939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22131246758444278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4864081696039864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12941149794987106, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6722490623282089, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9672174778645278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6836485336714124, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9998454058266131, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.567761493291873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2159662167511838, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5311797642695044, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.414483793000743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3202135523476786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2118501660307233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9321718278889926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.013199781278974143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09570342596612214, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7726501528689416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27115187150645975, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2754588156332178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33354625957394135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4864081696039864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9151375294563213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4325746355860534, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2750875456186725, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0354517170731956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9299294578500197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8207590486710872, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.304809126513474, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3377128955122632, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.584330938400476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.414483793000743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.534870294952458, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2118501660307233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8124990079520014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.013199781278974143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1388260350524393, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.750684957727116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27115187150645975, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3657771389800533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29577708351151116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4864081696039864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5121154244952679, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0815488597789042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.050600957065074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0354517170731956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6013119881479443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.061773991539852524, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.900150903355524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0284375228944316, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5559749566053025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3451437429231996, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3202135523476786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2118501660307233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8124990079520014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3660758982470135, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2991061611056965, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7726501528689416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16360274355655408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2754588156332178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33354625957394135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8762821119103994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.779394012439086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4325746355860534, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1580076336536442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19829537475802123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8691452539006532, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8207590486710872, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.567761493291873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3377128955122632, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.584330938400476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.414483793000743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0617273122004465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2118501660307233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2025977580831881, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10166575337485048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5435010646699996, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7726501528689416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27115187150645975, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2754588156332178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23288532598097156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4864081696039864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9151375294563213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5203321665182099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1580076336536442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0354517170731956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22345174978752502, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6854574411892518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.567761493291873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6160859968726462, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.584330938400476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.054499992804671, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0125243750757071, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2118501660307233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8124990079520014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.013199781278974143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5404193861173452, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7726501528689416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27115187150645975, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18174754245265273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33354625957394135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4416602106409817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9151375294563213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4325746355860534, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1580076336536442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0354517170731956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.640034024870773, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5832543222386355, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.567761493291873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5932670850911737, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4878383993859265, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5413836401856702, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3202135523476786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2118501660307233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8124990079520014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48291829004027603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5910554747358228, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.750684957727116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27115187150645975, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.166289363584939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27320175790250323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.403812233393415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.779394012439086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8109063006350565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.55085415876751, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0354517170731956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.640034024870773, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1313476286652264, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.567761493291873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2785281354957412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5736550654178809, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3451437429231996, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2904825108734388, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2118501660307233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2025977580831881, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.49710015367208793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.876820654945846, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7726501528689416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2739180435536041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2754588156332178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33354625957394135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4864081696039864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.779394012439086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4325746355860534, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6242757872382603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0354517170731956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2179365791576955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.061773991539852524, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.567761493291873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3377128955122632, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1095285929201326, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3451437429231996, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0617273122004465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2118501660307233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5978437017583582, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.187622429221226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7105781184944171, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.750684957727116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27115187150645975, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.166289363584939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27320175790250323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4864081696039864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.779394012439086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4325746355860534, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1580076336536442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19829537475802123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2179365791576955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.061773991539852524, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11019937357643839, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3377128955122632, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.584330938400476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5598306351761226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0617273122004465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2118501660307233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.281089269525426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0112881895807344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7316582207064932, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3098703912379475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24338236885671297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.166289363584939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5515175014597573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4864081696039864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12941149794987106, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6722490623282089, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9672174778645278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6836485336714124, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6370062438967774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9998454058266131, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.567761493291873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2159662167511838, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07042022287210115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6774789009422257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3202135523476786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2118501660307233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9321718278889926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.21382971853099378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09570342596612214, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1346945403128679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43164413512519056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22676588932340125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.699996650556921, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9206093572058622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8248593177673145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.360154900750808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5230500956273025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2011868308247774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2351503350766335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7590391180068276, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6250857430092212, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.037436278623096064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4528404300215514, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5121853256627941, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.514181116595211, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8474463244543944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7365313471729735, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7222842316864132, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25607598232092055, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1346945403128679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43164413512519056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22676588932340125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30191413467419903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9206093572058622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8248593177673145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.360154900750808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5230500956273025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2011868308247774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4316416985010691, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7590391180068276, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6250857430092212, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.037436278623096064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6567071514666156, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5121853256627941, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.514181116595211, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8474463244543944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7365313471729735, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7222842316864132, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25607598232092055, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.095172280395523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16580761834514596, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22676588932340125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.699996650556921, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5937011139489519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.30751066754875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16760130882340904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5230500956273025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4234918486647492, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2351503350766335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7590391180068276, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6250857430092212, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5420009687374409, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.512261264375101, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5121853256627941, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.514181116595211, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9945352353355394, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3975030010000462, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7222842316864132, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4840895103382453, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1346945403128679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43164413512519056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22676588932340125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6299054119232411, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7807204648202175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8248593177673145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.360154900750808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5230500956273025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2011868308247774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2351503350766335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7590391180068276, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6250857430092212, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.037436278623096064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4528404300215514, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5121853256627941, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.514181116595211, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8474463244543944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7365313471729735, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7222842316864132, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7784120787069772, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1346945403128679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43164413512519056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22676588932340125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.699996650556921, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9206093572058622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22949112106302438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.360154900750808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5230500956273025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2011868308247774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2351503350766335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.35477167904183343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6250857430092212, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1575276403380128, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4528404300215514, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5121853256627941, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.514181116595211, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0933857333994834, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7365313471729735, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09117245418628195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25607598232092055, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.095172280395523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2034363226094647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22676588932340125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.699996650556921, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0175841640456953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8248593177673145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.360154900750808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5230500956273025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4528901220426449, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2351503350766335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7590391180068276, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6250857430092212, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20790756279362133, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4528404300215514, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5121853256627941, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.514181116595211, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9945352353355394, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7365313471729735, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4077077198188066, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7988374894350954, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8690671889386723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43164413512519056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22676588932340125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.699996650556921, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9206093572058622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8248593177673145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.360154900750808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6775158665313548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2011868308247774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2351503350766335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7590391180068276, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6250857430092212, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1575276403380128, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4528404300215514, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5121853256627941, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2599361646122331, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5161818863550174, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7365313471729735, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7222842316864132, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25607598232092055, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1346945403128679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43164413512519056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22676588932340125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.699996650556921, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9206093572058622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9834797444694526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.360154900750808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5230500956273025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36948866608617376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2351503350766335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7590391180068276, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6250857430092212, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.037436278623096064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6880390530651088, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5121853256627941, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.43870876462897473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8474463244543944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7365313471729735, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7222842316864132, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25607598232092055, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.095172280395523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43164413512519056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22676588932340125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.699996650556921, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.111062451413458, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8248593177673145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.360154900750808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04402978944262009, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2011868308247774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2351503350766335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7590391180068276, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6250857430092212, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.766743631134349, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4528404300215514, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.317505307643958, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9978261674504421, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8474463244543944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.032796346271945, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7222842316864132, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2539642574979526, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.061241023554095664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5629153918950427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.296788548431852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5138363403264431, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6632451404386095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6685807785773592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.460007058009179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9477005252589494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26653744800776236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.183374162233801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6272484925989802, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.125789597244412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9656239365848545, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1683399780534094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.347785448183756, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15560464783495292, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3803814156018597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3501103007116546, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.32667374114545067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7755623475223503, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.061241023554095664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3486183191207509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.296788548431852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9213997452458214, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.005716312300933, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6685807785773592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.882712446113465, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9477005252589494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26653744800776236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852799243781873, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.702538194527344, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.125789597244412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.3823355433184927, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8351533047141384, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7581146760570985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15560464783495292, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3803814156018597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3501103007116546, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9474502706942851, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7755623475223503, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.880376689191389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5145615874840452, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3418327964008172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6352654754693172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6632451404386095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1723906451110135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.320212743354348, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.148099754477855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16248311140228366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.485498815050054, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9352557496723888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.125789597244412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8912614544926718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9549961426161695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7212140006003573, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15560464783495292, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.626796845018436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2585838214195475, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0832223356713475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6200080635461007, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.880376689191389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5030859013853186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.296788548431852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6352654754693172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6632451404386095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7571593975415638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.320212743354348, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.148099754477855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26653744800776236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.055924127000658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19666700441528107, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.125789597244412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9997070354256996, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.010886945751409804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.593036435632381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15560464783495292, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5661874867724315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2585838214195475, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8656275110178282, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0319202017186742, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42108052761648596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5030859013853186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11773925873799695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6352654754693172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6632451404386095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3390966351679405, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.615018170869015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.148099754477855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5228722840569413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.183374162233801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6272484925989802, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.125789597244412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9656239365848545, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9401801335961038, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.6052857813772077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15560464783495292, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5661874867724315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2585838214195475, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5208299265160145, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0319202017186742, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.686186155094211, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5030859013853186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3418327964008172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8718999422364568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6632451404386095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6685807785773592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.460007058009179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.191348976430035, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6134431205569864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.055924127000658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9352557496723888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.802414742724503, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9656239365848545, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0245571214869265, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.347785448183756, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15560464783495292, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3803814156018597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3501103007116546, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0832223356713475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0319202017186742, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.880376689191389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5030859013853186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3418327964008172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47326270269351234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6632451404386095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1723906451110135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.320212743354348, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.148099754477855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16248311140228366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.055924127000658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9352557496723888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.125789597244412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8594769014617296, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9549961426161695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1759340202821775, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15560464783495292, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5661874867724315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2585838214195475, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13000234592801752, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0319202017186742, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.061241023554095664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5030859013853186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.296788548431852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5138363403264431, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6632451404386095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2916963535793733, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.320212743354348, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9477005252589494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16248311140228366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.183374162233801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9352557496723888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.125789597244412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.429197297895764, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1683399780534094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7212140006003573, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4822486446658459, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0624092150088664, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2585838214195475, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.32667374114545067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2990592191789805, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.880376689191389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5602607596367497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3234075110731362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3639796254230066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6632451404386095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1723906451110135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.320212743354348, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.148099754477855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16248311140228366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.055924127000658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9352557496723888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.125789597244412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3374620781739064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9549961426161695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7212140006003573, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15560464783495292, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5661874867724315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6111180825415031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0832223356713475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1552182071308956, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.880376689191389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32585596585854687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.296788548431852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.849463529274116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.005716312300933, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5552313559149054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.551882801591607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.148099754477855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16248311140228366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.055924127000658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9352557496723888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.125789597244412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3374620781739064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8351533047141384, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7212140006003573, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15560464783495292, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3803814156018597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9980381910813197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0832223356713475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0319202017186742, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.061241023554095664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6822124021954102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.296788548431852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5138363403264431, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6632451404386095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6685807785773592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.460007058009179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9477005252589494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26653744800776236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.183374162233801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6272484925989802, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.125789597244412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9656239365848545, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1683399780534094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8045226372741654, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15560464783495292, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0180494286266457, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7193682946393222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.32667374114545067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7755623475223503, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22549317835661636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.542045080658291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6239479084344401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6352654754693172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6632451404386095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6685807785773592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.460007058009179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.148099754477855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1890162395478054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8578623173459381, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6272484925989802, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.125789597244412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9656239365848545, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.951862406773517, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.936235063917829, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05617476007871508, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4471911464423666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3107314362686174, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0832223356713475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0319202017186742, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8751581734455289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2535484451852368, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.006469976880453698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39220819990037303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22100083360084408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8495828159418968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.579180828448708, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4620146906794427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02403131646919937, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.039652838368170684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.043449713277957, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7981339883951524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4030038078105864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3914473209943271, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8890657815822129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.088345651164237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9396848104572222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3785415743332296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3959420231355115, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8751581734455289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.686884849319612, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9350699458533809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.027921526689958398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4895638844935667, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8495828159418968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.148126698922986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0998958685529243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10821907860775012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.256415855531225, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3265270155002804, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.043449713277957, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7981339883951524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4030038078105864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3914473209943271, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8890657815822129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.088345651164237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3567680169397471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9136823691570659, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3959420231355115, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8751581734455289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2535484451852368, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.006469976880453698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39220819990037303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22100083360084408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5502308478024958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.77217514340492, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2448435029547111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02403131646919937, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.039652838368170684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.043449713277957, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8708052303072895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6716469503867168, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3914473209943271, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8890657815822129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31402109885525165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3567680169397471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1987967414814695, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7163572065441663, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8751581734455289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7239777261097629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.006469976880453698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1013638203964071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05753285255782267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8495828159418968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.579180828448708, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35807817652805823, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02403131646919937, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5449679730941916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06379550817283446, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.043449713277957, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3708507325821437, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.674815536070517, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2854908500361737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7694472904441801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2373653615942295, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9396848104572222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3785415743332296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3959420231355115, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2704638946645288, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2535484451852368, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2317122407492034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.027921526689958398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4895638844935667, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5502308478024958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.148126698922986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0998958685529243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10821907860775012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8634305904314017, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7365691060995836, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.001766181461222871, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8708052303072895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4030038078105864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4925020628579355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5121855188359952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7596393926395126, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3567680169397471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9136823691570659, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4679478660834118, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8751581734455289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16188909050831124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.006469976880453698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7411685815504491, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22100083360084408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8495828159418968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.812163553015563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7011712186346742, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02403131646919937, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7182290701798628, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.620536459444495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3708507325821437, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4030038078105864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2854908500361737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7694472904441801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5142960212170611, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1160841177908156, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3785415743332296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3959420231355115, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3077685511783045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2535484451852368, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2749244618339426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1302142365664507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1965540553404886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8495828159418968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.579180828448708, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4620146906794427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02403131646919937, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06379550817283446, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.569188497208875, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7981339883951524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7000135114916723, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3914473209943271, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0300481678196878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5142960212170611, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.922695150367662, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.250582015078711, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3959420231355115, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1890830532798757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8745571813481486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.006469976880453698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4522368884849597, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22100083360084408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8495828159418968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.579180828448708, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.815189797917036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02403131646919937, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.039652838368170684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.043449713277957, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7981339883951524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4030038078105864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3914473209943271, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8890657815822129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5142960212170611, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6861197655657418, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3785415743332296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5589244416839245, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9631722263400365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27335569048822733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.006469976880453698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39220819990037303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.077299472202608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8495828159418968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.214274126726103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4620146906794427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1985238775819856, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.172209581138472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.039652838368170684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.0924521765830955, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7981339883951524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4030038078105864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3914473209943271, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8890657815822129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.639299573679285, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9396848104572222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8596884550571942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3959420231355115, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8751581734455289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7239777261097629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.006469976880453698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.027921526689958398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22100083360084408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8634366367823291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.284606976666472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7011712186346742, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10821907860775012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8634305904314017, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.039652838368170684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.043449713277957, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3708507325821437, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4030038078105864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4925020628579355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2937908888707774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.13711457933481, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7242856090211797, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6749616605503563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5450956366860381, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8751581734455289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7239777261097629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.006469976880453698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39220819990037303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22100083360084408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8495828159418968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.579180828448708, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4620146906794427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3704006330487155, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1409227205890087, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06379550817283446, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.081651533439838, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3708507325821437, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4030038078105864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3914473209943271, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2563533534161495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5142960212170611, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9396848104572222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3785415743332296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1044899962611336, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8751581734455289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2535484451852368, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.006469976880453698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.027921526689958398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48938024716748163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.820345632969953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.148126698922986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0998958685529243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43793438759274095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8634305904314017, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.039652838368170684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.043449713277957, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11348979035915985, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4030038078105864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.45115180626194906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8890657815822129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.13711457933481, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4323149730990263, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9136823691570659, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4679478660834118, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.275967334467412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2807578116969328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.166289363584939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07695928704864241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3619277007190402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8495828159418968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.461658476952673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3399459424197264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3227509710404812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.039652838368170684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.862840260332169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2159662167511838, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5311797642695044, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.414483793000743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3202135523476786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44449487803282217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.983686892275168, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5403998885574721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.652415745213189, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1646637091693037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15130503430361592, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.166289363584939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5073628487052937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3619277007190402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9685629581183435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.204618708754691, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3399459424197264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3227509710404812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7536253800630874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9820097642629118, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5481781537330166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.784829887338072, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.414483793000743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0651630731916089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44449487803282217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9877815546701313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15244234517840255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.652415745213189, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.275967334467412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2807578116969328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.166289363584939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07695928704864241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.294708498322732, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8495828159418968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.461658476952673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3399459424197264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3227509710404812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.039652838368170684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.862840260332169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2159662167511838, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5311797642695044, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9659248102154958, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.754893189613467, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45398789489439384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.983686892275168, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5403998885574721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8357101966811433, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9885188382707186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7661936010752685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41280168842568643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07695928704864241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3619277007190402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8495828159418968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.461658476952673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3399459424197264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3227509710404812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4050968411907245, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.039652838368170684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5286841193215117, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.009750403548072, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5311797642695044, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.414483793000743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3202135523476786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4737790141412628, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5051605280845626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5403998885574721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2645995035546325, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1646637091693037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2807578116969328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.166289363584939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07695928704864241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3619277007190402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8495828159418968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.35034679994645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3399459424197264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5889419688744343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4050968411907245, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.039652838368170684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.862840260332169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2159662167511838, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2928240394655908, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9777208775213346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3202135523476786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.640957450314288, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.983686892275168, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5403998885574721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3224554318537285, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.275967334467412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2807578116969328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.166289363584939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07695928704864241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3619277007190402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8495828159418968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.50632132877363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0425172837155081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9247159471240131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.039652838368170684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.862840260332169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6590818860563591, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5311797642695044, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.414483793000743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4463327773999912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13317273893503662, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.983686892275168, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5403998885574721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.652415745213189, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.275967334467412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2807578116969328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29506168203849625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07695928704864241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3619277007190402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8495828159418968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.184040142058226, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3399459424197264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3227509710404812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4002668683811278, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.862840260332169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2159662167511838, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5311797642695044, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.414483793000743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.581533402195193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44449487803282217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.983686892275168, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5403998885574721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.652415745213189, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1646637091693037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2807578116969328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41280168842568643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07695928704864241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3619277007190402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8495828159418968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.461658476952673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.324763551186035, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3227509710404812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.002868232177815608, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.862840260332169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.009750403548072, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5311797642695044, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.414483793000743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.26254128597947, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5624115016133453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9877815546701313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15244234517840255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3224554318537285, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0009093109736049154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1656773325589604, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.035953735118612995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5881582306367564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.122870706305008, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7859033968760537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1722850446807622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9429570870914457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7684339590266187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3111148450603265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4984205409427785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5344141262565227, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.171811863492654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.40466618591606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2518538596145654, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8528519825213747, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3402825690439908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7517491062926961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.011698971646487, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3020462166505239, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0009093109736049154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1656773325589604, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8865445035304267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5072290233878158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9077824178904159, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7859033968760537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1722850446807622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4748500108202287, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7684339590266187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3111148450603265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4984205409427785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5344141262565227, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1249043595139168, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3413618984677234, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24594040836429215, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.376718120161557, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3402825690439908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7517491062926961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.011698971646487, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.197198011223512, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0009093109736049154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3910387552944344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8865445035304267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5881582306367564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8858444313572584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7859033968760537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1722850446807622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9429570870914457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.011705213009755133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3342199880224697, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4984205409427785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5344141262565227, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5690321734470842, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3413618984677234, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24594040836429215, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9230715469287047, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2454221641920835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7517491062926961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.011698971646487, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.197198011223512, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7625020394201699, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1656773325589604, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8865445035304267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5881582306367564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8292512435338859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1719674398569968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1722850446807622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.790498382510937, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7684339590266187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.922622090329863, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7906626044609488, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5344141262565227, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8430859449860157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3413618984677234, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24594040836429215, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.376718120161557, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3402825690439908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7517491062926961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.011698971646487, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1409012918823391, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0009093109736049154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1656773325589604, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8865445035304267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5881582306367564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.122870706305008, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04937500093902891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1722850446807622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9429570870914457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7684339590266187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3111148450603265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4984205409427785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5344141262565227, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1249043595139168, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3413618984677234, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5079721008958491, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.376718120161557, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3402825690439908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7517491062926961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9570712344366972, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.064670335827043, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769117878238471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6783985947425093, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2721486705699123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8024126324086129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.425504746880504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8897336117242087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.23312269223047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6866405467261376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6362446212018795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25722230139868696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.9416511139485344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7912005511479769, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4030038078105864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.47778964826332027, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3860410681715574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.088345651164237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2912830789787546, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8827679889399374, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3959420231355115, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7933911227366117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35164170996054694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2721486705699123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3121157150253821, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.425504746880504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8897336117242087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.934244292658848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6866405467261376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23723532317137094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9474920536627163, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.113591264973714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.045783947651043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.229437297910776, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556513909822382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.536609152321537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.088345651164237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8012940287922069, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6691613587681153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.49334092670675, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769117878238471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8091817929646492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2721486705699123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8024126324086129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.425504746880504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8897336117242087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.23312269223047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6866405467261376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23723532317137094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25722230139868696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.115528604336745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.045783947651043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4030038078105864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556513909822382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.536609152321537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.088345651164237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8171169885991743, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6691613587681153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3959420231355115, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.45663797611508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8091817929646492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2721486705699123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.63348580861271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.425504746880504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9375445435838485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.23312269223047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2859413755046734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23825833162545046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3257691992629086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24608226570294564, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.115528604336745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.045783947651043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4030038078105864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.589716936741165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10525089091568873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.088345651164237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8012940287922069, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.030584777817602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3959420231355115, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769117878238471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8091817929646492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2721486705699123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8024126324086129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7234969690645537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8897336117242087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.23312269223047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6866405467261376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23723532317137094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19713625110874114, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.115528604336745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.045783947651043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4030038078105864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556513909822382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.536609152321537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2160637201739803, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8012940287922069, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6691613587681153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3959420231355115, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769117878238471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8091817929646492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2721486705699123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8024126324086129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48995369614984097, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8897336117242087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.23312269223047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15556273860378744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23723532317137094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9004181640818627, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3741044538853352, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.614830039874105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.045783947651043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4030038078105864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556513909822382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.06909475888690819, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.088345651164237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0947415375436518, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6691613587681153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3959420231355115, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769117878238471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5631323989255204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2721486705699123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8024126324086129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14461927165263905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8897336117242087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.23312269223047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6866405467261376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18350818028924915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8300003759745058, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25722230139868696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.115528604336745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8869271450111743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4030038078105864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556513909822382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6970853360854075, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.088345651164237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8012940287922069, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6691613587681153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7583756613705341, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769117878238471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8091817929646492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3170467305631093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8024126324086129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.425504746880504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7811778654979442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.23312269223047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6866405467261376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23723532317137094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25722230139868696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.115528604336745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.41215183974906766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4030038078105864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556513909822382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0755523680898409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.088345651164237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.868164276504008, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6691613587681153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3959420231355115, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.5062188839521085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8091817929646492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2721486705699123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1046974583667362, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.425504746880504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8897336117242087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.557982697645063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6866405467261376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15950714976410815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25722230139868696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08281086505458268, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1685829243931716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4030038078105864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2676541925890434, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12015891400360557, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.088345651164237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8012940287922069, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7808796073216087, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.06648307005675624, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769117878238471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8091817929646492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2168616514900403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8024126324086129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.425504746880504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8897336117242087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.23312269223047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6866405467261376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22879252601814556, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1902084569497595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25722230139868696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.115528604336745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.045783947651043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4030038078105864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556513909822382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.536609152321537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9341886473138655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8012940287922069, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2218949111069078, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3959420231355115, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769117878238471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8091817929646492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5060279173590465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8024126324086129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.425504746880504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8897336117242087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.503120389017477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7089009586962886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23723532317137094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5052599854079497, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.115528604336745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.045783947651043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.310328212219937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556513909822382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.536609152321537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.088345651164237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7493322368250751, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19249370382718367, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.044826917476206, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769117878238471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4786081862771759, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2721486705699123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8024126324086129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.425504746880504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0407046692271664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.23312269223047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5630669840821626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23723532317137094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25722230139868696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.115528604336745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3504810894532976, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4030038078105864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556513909822382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7445211544190515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.088345651164237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8012940287922069, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6691613587681153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9190909591953096, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769117878238471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3171815332901489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2721486705699123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04640130488261729, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.425504746880504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.063489693104711, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.748300350891841, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6866405467261376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23723532317137094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6156218969197347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25722230139868696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.115528604336745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.045783947651043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.468819057963546, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556513909822382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.536609152321537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.088345651164237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8012940287922069, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07521116540168826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6716837909366927, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.115718080558247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8091817929646492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15294547646262013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8024126324086129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.425504746880504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8897336117242087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.23312269223047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6866405467261376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36169815497347524, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15671406958425088, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.294546487215888, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.045783947651043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4030038078105864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3954752840213536, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.536609152321537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.088345651164237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8012940287922069, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6691613587681153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3959420231355115, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769117878238471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8091817929646492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2721486705699123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8024126324086129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.425504746880504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8897336117242087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.23312269223047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4643716702081966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23723532317137094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6060006084172826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.427642831535201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.084905232952531, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4030038078105864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556513909822382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.536609152321537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.088345651164237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8012940287922069, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6691613587681153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3959420231355115, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5694606895985825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5868495435628579, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9152889013197414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5079659489024235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2770796463061522, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1072659802463973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.919732118663286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4756745985215363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25887697970552015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8648480591237624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8227087855201182, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.306731158854177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3074978784819615, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9406113136203555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1887824679728936, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4285996199159118, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7324604593884647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7491315649727609, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.011698971646487, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6830026822358508, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8470239795987635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.082554858204153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1926010753785956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5079659489024235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5943084351589678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1072659802463973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9228347484748509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4756745985215363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4827105186740549, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8648480591237624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8227087855201182, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0174446138063655, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.327687117108002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.808530719366776, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2419465774489757, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6003051386237978, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7835531205240429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.540647743214315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0794928891969944, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6830026822358508, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8470239795987635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5868495435628579, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9152889013197414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5079659489024235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5943084351589678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1072659802463973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9228347484748509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4756745985215363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9218052783127609, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6307148238472415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8227087855201182, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0174446138063655, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3074978784819615, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5623422951728805, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2419465774489757, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19416717287784213, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.323514560062943, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.540647743214315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.011698971646487, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2554112909214246, enabled: true}
species:
  - id: 110
    best_fitness: 1.6898265817498626
    last_improved: 85
    created: 77
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006]
    representative:
      id: 9902
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.5343223588724753, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3724985024706817, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6459787271664668, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9645965659058793, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8086610059143464, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.22105337593690677, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.23970887265730373, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.58350247592603, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.289557987386647, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.6418490082630384, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.1861571327385616, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.056755210745977, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2884384421451186, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.9807918514432346, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.24759443741633036, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.9166922875928472, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.000716887062026, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6346515635672514, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -3.117456255130982, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.016848079001067662, enabled: true}
  - id: 123
    best_fitness: 1.6898265817498626
    last_improved: 88
    created: 84
    members: [10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10097, 10098, 10099]
    representative:
      id: 9911
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5118669358984163, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.2194124533685612, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.591388570041731, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5079659489024235, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6543990357492904, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7859033968760537, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9228347484748509, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4899440068249006, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.24010077067387042, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.9737633841589621, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8817586602177817, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4271054411093659, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.1255451670586951, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.5623422951728805, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.815652373376828, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8726155270213626, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.112275240179327, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.540647743214315, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.011698971646487, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.7448932140567943, enabled: true}
  - id: 124
    best_fitness: 1.6898265817498626
    last_improved: 97
    created: 84
    members: [10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025]
    representative:
      id: 9926
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.3700271933249857, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7246398863709411, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.1981692939377098, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.329437849256857, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.419436361508065, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.28821897671561825, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.5399187180702942, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.253809232373011, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.028003781256217393, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.46648042889262464, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5850013418448087, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.3838082195022456, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.1618271435914314, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.146694308504509, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.7633365893476267, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.0285005385752304, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.713097275365309, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.3218816543470395, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8993293130732813, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -5.796155195555027, enabled: true}
  - id: 125
    best_fitness: 1.6898265817498626
    last_improved: 86
    created: 85
    members: [10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035]
    representative:
      id: 9932
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.750684957727116, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.27115187150645975, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.166289363584939, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.27320175790250323, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.4864081696039864, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.779394012439086, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.4325746355860534, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.1580076336536442, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.19829537475802123, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.2179365791576955, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.061773991539852524, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.567761493291873, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.3377128955122632, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.584330938400476, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.3451437429231996, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.0617273122004465, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.2118501660307233, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.2025977580831881, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9774006024747706, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7563731963820508, enabled: true}
  - id: 129
    best_fitness: 1.6898265817498626
    last_improved: 94
    created: 90
    members: [10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044]
    representative:
      id: 9945
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.095172280395523, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.43164413512519056, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.22676588932340125, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.699996650556921, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9206093572058622, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8248593177673145, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.360154900750808, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5230500956273025, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.2011868308247774, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2351503350766335, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7590391180068276, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6250857430092212, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.1575276403380128, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.4528404300215514, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5121853256627941, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.514181116595211, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.9945352353355394, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.7365313471729735, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7222842316864132, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.25607598232092055, enabled: true}
  - id: 134
    best_fitness: 1.6898265817498626
    last_improved: 93
    created: 93
    members: [10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056]
    representative:
      id: 9952
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.880376689191389, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5030859013853186, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.3418327964008172, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6352654754693172, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.6632451404386095, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1723906451110135, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.320212743354348, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.148099754477855, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.16248311140228366, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 4.055924127000658, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9352557496723888, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.125789597244412, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.3374620781739064, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.9549961426161695, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.7212140006003573, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.15560464783495292, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.5661874867724315, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2585838214195475, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0832223356713475, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0319202017186742, enabled: true}
  - id: 135
    best_fitness: 1.6898265817498626
    last_improved: 93
    created: 93
    members: [10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10083]
    representative:
      id: 9965
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8751581734455289, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.24305905063091438, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.006469976880453698, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.39220819990037303, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.22100083360084408, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8495828159418968, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.579180828448708, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4620146906794427, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.02403131646919937, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7943361460200032, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.043449713277957, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.7981339883951524, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.4030038078105864, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.07075711951755037, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8890657815822129, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.088345651164237, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.9396848104572222, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.3785415743332296, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3959420231355115, enabled: true}
  - id: 137
    best_fitness: 1.6898265817498626
    last_improved: 94
    created: 94
    members: [10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076]
    representative:
      id: 9977
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.381899551187921, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6004013109046769, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5286502541694154, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3159606715216114, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.3619277007190402, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8495828159418968, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.461658476952673, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.590983889969415, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1904502224539826, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.6549343130199572, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.039652838368170684, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.862840260332169, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.2677530333291025, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.5311797642695044, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.414483793000743, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.3202135523476786, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.44449487803282217, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.983686892275168, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2804727504907384, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5972092200313772, enabled: true}
  - id: 140
    best_fitness: 0.9502584248966159
    last_improved: 99
    created: 96
    members: [10077, 10078, 10079, 10080, 10081]
    representative:
      id: 9981
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.0009093109736049154, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0961167915395984, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.301743538636033, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5079659489024235, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5174510719806023, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7859033968760537, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.3975236866297721, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9429570870914457, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.2467515913324027, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.3111148450603265, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4984205409427785, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5221995742159442, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.1249043595139168, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.8064278312097422, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.22879742791033036, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.0707073548919626, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.3402825690439908, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7894706746641686, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.011698971646487, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.197198011223512, enabled: true}
  - id: 144
    best_fitness: 1.4688326283224795
    last_improved: 99
    created: 98
    members: [10082, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096]
    representative:
      id: 9996
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.769117878238471, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8091817929646492, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2721486705699123, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8024126324086129, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.425504746880504, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.8897336117242087, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 5.23312269223047, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6866405467261376, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.23723532317137094, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.0087114720845696, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.25722230139868696, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.115528604336745, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.045783947651043, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.4030038078105864, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.2556513909822382, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.536609152321537, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.088345651164237, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8012940287922069, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6691613587681153, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3959420231355115, enabled: true}
champion:
  fitness: 1.6898265817498626
  generation: 2
  genome:
    id: 291
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9438440410163672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48134358586190795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5122445457630072, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08503821940534118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.037462091610299605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7425095199054014, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6710378247043596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4960898786383111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42011918344011223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6388216313113415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8623860524967908, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8184661303494736, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8780738252902824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3670626654769834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3814889323474513, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0119111317463967, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9901081623645427, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0055068767444852, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2533892980908503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.11306136666723354, enabled: true}
history:
  - [0, 0.7372395739106137, 0.026522126197643672, 0.11813473715466913, 0, 52, 3, 6, 20, 0]
  - [1, 1.3204268512473947, 0.10492021671986806, 0.23247382102501007, 0, 108, 4, 6, 20, 0]
  - [2, 1.6898265817498626, 0.16791292650148665, 0.30000721232529415, 0, 291, 4, 6, 20, 0]
  - [3, 1.6898265817498626, 0.2310112440419549, 0.3521535574351799, 0, 341, 8, 6, 20, 0]
  - [4, 1.6898265817498626, 0.4559744585633426, 0.5334823390949519, 0, 400, 5, 6, 20, 0]
  - [5, 1.6898265817498626, 0.49814661623599493, 0.5422603381010512, 0, 500, 6, 6, 20, 0]
  - [6, 1.6898265817498626, 0.5107838842325658, 0.5283303590786795, 0, 600, 5, 6, 20, 0]
  - [7, 1.6898265817498626, 0.48556207136469814, 0.48800106867519993, 0, 700, 6, 6, 20, 0]
  - [8, 1.6898265817498626, 0.5122118846049747, 0.4239704450778663, 0, 800, 8, 6, 20, 0]
  - [9, 1.6898265817498626, 0.5244147717335685, 0.44925970411461874, 0, 900, 9, 6, 20, 0]
  - [10, 1.6898265817498626, 0.49749933734353396, 0.4623300183561585, 0, 1000, 9, 6, 20, 0]
  - [11, 1.6898265817498626, 0.5515341411918172, 0.5185016745512748, 0, 1100, 10, 6, 20, 0]
  - [12, 1.6898265817498626, 0.5868540604703033, 0.5077742506734706, 0, 1200, 10, 6, 20, 0]
  - [13, 1.6898265817498626, 0.7095873974191069, 0.582646496528679, 0, 1300, 9, 6, 20, 0]
  - [14, 1.6898265817498626, 0.5540238283684868, 0.5866348587280854, 0, 1400, 8, 6, 20, 0]
  - [15, 1.6898265817498626, 0.6835018609864547, 0.6221768317044544, 0, 1500, 8, 6, 20, 0]
  - [16, 1.6898265817498626, 0.6603032296692849, 0.596748254191862, 0, 1600, 9, 6, 20, 0]
  - [17, 1.6898265817498626, 0.7413526177888085, 0.6325342368099832, 0, 1700, 9, 6, 20, 0]
  - [18, 1.6898265817498626, 0.7533810888842851, 0.6037641623145306, 0, 1800, 9, 6, 20, 0]
  - [19, 1.6898265817498626, 0.8064362270214531, 0.6069268241288449, 0, 1900, 8, 6, 20, 0]
  - [20, 1.6898265817498626, 0.7581720711219029, 0.5934381217929908, 0, 2000, 9, 6, 20, 0]
  - [21, 1.6898265817498626, 0.8550574604980896, 0.6117442905286177, 0, 2100, 13, 6, 20, 0]
  - [22, 1.6898265817498626, 0.7642607962651674, 0.6247508417584213, 0, 2200, 11, 6, 20, 0]
  - [23, 1.6898265817498626, 0.8355992981745074, 0.603494660404656, 0, 2301, 11, 6, 20, 0]
  - [24, 1.6898265817498626, 0.7724438824495704, 0.622982451510632, 0, 2400, 10, 6, 20, 0]
  - [25, 1.6898265817498626, 0.7262613941715322, 0.5849094558807052, 0, 2500, 8, 6, 20, 0]
  - [26, 1.6898265817498626, 0.7322235971586183, 0.5796507031166892, 0, 2600, 8, 6, 20, 0]
  - [27, 1.6898265817498626, 0.7312083863993721, 0.5839865411437308, 0, 2700, 8, 6, 20, 0]
  - [28, 1.6898265817498626, 0.6931275164606783, 0.601530796306987, 0, 2800, 10, 6, 20, 0]
  - [29, 1.6898265817498626, 0.7715185919992069, 0.6413284363660403, 0, 2900, 10, 6, 20, 0]
  - [30, 1.6898265817498626, 0.7062187658575882, 0.5912051135862307, 0, 3000, 9, 6, 20, 0]
  - [31, 1.6898265817498626, 0.625037872753514, 0.5620063491515271, 0, 3100, 10, 6, 20, 0]
  - [32, 1.6898265817498626, 0.7211403566362904, 0.6180727483506273, 0, 3200, 11, 6, 20, 0]
  - [33, 1.6898265817498626, 0.9071611548683752, 0.6492443989372275, 0, 3300, 12, 6, 20, 0]
  - [34, 1.6898265817498626, 0.7420277966834194, 0.5939684532494741, 0, 3400, 10, 6, 20, 0]
  - [35, 1.6898265817498626, 0.8191063508268652, 0.5750073643406404, 0, 3500, 13, 6, 20, 0]
  - [36, 1.6898265817498626, 0.8167816629186737, 0.6514977814506002, 0, 3600, 11, 6, 20, 0]
  - [37, 1.6898265817498626, 0.814606888998717, 0.6210679634604458, 0, 3700, 12, 6, 20, 0]
  - [38, 1.6898265817498626, 0.8949560722996002, 0.6316917780918646, 0, 3800, 10, 6, 20, 0]
  - [39, 1.6898265817498626, 0.7914035166092047, 0.6477014932101639, 0, 3900, 8, 6, 20, 0]
  - [40, 1.6898265817498626, 0.7857441522886365, 0.5967748907104684, 0, 4000, 7, 6, 20, 0]
  - [41, 1.6898265817498626, 0.7931175229088698, 0.6289021317547291, 0, 4100, 7, 6, 20, 0]
  - [42, 1.6898265817498626, 0.8919210132225648, 0.6448647138196758, 0, 4200, 7, 6, 20, 0]
  - [43, 1.6898265817498626, 0.8771594701735043, 0.6810894376942547, 0, 4300, 9, 6, 20, 0]
  - [44, 1.6898265817498626, 0.8124011763204425, 0.6192928345067756, 0, 4400, 8, 6, 20, 0]
  - [45, 1.6898265817498626, 0.8622593926379021, 0.6711188602125996, 0, 4500, 8, 6, 20, 0]
  - [46, 1.6898265817498626, 0.791403281195715, 0.6373949487921362, 0, 4600, 9, 6, 20, 0]
  - [47, 1.6898265817498626, 0.7553975094066127, 0.6354570741012145, 0, 4700, 10, 6, 20, 0]
  - [48, 1.6898265817498626, 0.68375196100712, 0.5931480358422877, 0, 4800, 10, 6, 20, 0]
  - [49, 1.6898265817498626, 0.8520473402824016, 0.6537218659408777, 0, 4900, 10, 6, 20, 0]
  - [50, 1.6898265817498626, 0.7533678018070639, 0.5700928491784155, 0, 5000, 9, 6, 20, 0]
  - [51, 1.6898265817498626, 0.6729564560051324, 0.609529617608078, 0, 5100, 9, 6, 20, 0]
  - [52, 1.6898265817498626, 0.6715854765248592, 0.6229637581324144, 0, 5200, 9, 6, 20, 0]
  - [53, 1.6898265817498626, 0.735636658366923, 0.6146537300425846, 0, 5300, 9, 6, 20, 0]
  - [54, 1.6898265817498626, 0.6763464281820533, 0.5837035300165623, 0, 5400, 14, 6, 20, 0]
  - [55, 1.6898265817498626, 0.708769811960618, 0.6329735386735087, 0, 5500, 16, 6, 20, 0]
  - [56, 1.6898265817498626, 0.8058731492618121, 0.6564756025090406, 0, 5600, 11, 6, 20, 0]
  - [57, 1.6898265817498626, 0.7353014362896529, 0.6249940584960518, 0, 5700, 10, 6, 20, 0]
  - [58, 1.6898265817498626, 0.849067321579686, 0.6470449694281538, 0, 5800, 9, 6, 20, 0]
  - [59, 1.6898265817498626, 0.7180236976774989, 0.6118434433374349, 0, 5900, 10, 6, 20, 0]
  - [60, 1.6898265817498626, 0.929191727857227, 0.6348202398479783, 0, 6000, 11, 6, 20, 0]
  - [61, 1.6898265817498626, 0.6828288683542462, 0.5724811083146536, 0, 6100, 12, 6, 20, 0]
  - [62, 1.6898265817498626, 0.659057099309843, 0.5894498340210249, 0, 6200, 12, 6, 20, 0]
  - [63, 1.6898265817498626, 0.7855369913112611, 0.6347172248933102, 0, 6300, 11, 6, 20, 0]
  - [64, 1.6898265817498626, 0.7923043589990841, 0.644848484218105, 0, 6400, 12, 6, 20, 0]
  - [65, 1.6898265817498626, 0.7114316381957804, 0.6154378640566635, 0, 6500, 13, 6, 20, 0]
  - [66, 1.6898265817498626, 0.7050134993803553, 0.5901469739588184, 0, 6600, 14, 6, 20, 0]
  - [67, 1.6898265817498626, 0.6908883499090988, 0.5664900020806538, 0, 6700, 13, 6, 20, 0]
  - [68, 1.6898265817498626, 0.7574375706786867, 0.6184784961472214, 0, 6800, 11, 6, 20, 0]
  - [69, 1.6898265817498626, 0.787269021269601, 0.5945001952739359, 0, 6900, 10, 6, 20, 0]
  - [70, 1.6898265817498626, 0.6876318674366615, 0.5606967277425116, 0, 7000, 10, 6, 20, 0]
  - [71, 1.6898265817498626, 0.718075216743652, 0.5641844950194155, 0, 7100, 8, 6, 20, 0]
  - [72, 1.6898265817498626, 0.7870066034514989, 0.6057061591674313, 0, 7200, 8, 6, 20, 0]
  - [73, 1.6898265817498626, 0.7398147105174911, 0.6059939315028711, 0, 7300, 9, 6, 20, 0]
  - [74, 1.6898265817498626, 0.7276358627584392, 0.5608637878123862, 0, 7400, 7, 6, 20, 0]
  - [75, 1.6898265817498626, 0.7174248784916405, 0.5983182453257131, 0, 7500, 8, 6, 20, 0]
  - [76, 1.6898265817498626, 0.5853542195332663, 0.5389664228527445, 0, 7600, 7, 6, 20, 0]
  - [77, 1.6898265817498626, 0.6873018055540246, 0.5093544462440192, 0, 7700, 11, 6, 20, 0]
  - [78, 1.6898265817498626, 0.6809293842937307, 0.5763275962095271, 0, 7800, 9, 6, 20, 0]
  - [79, 1.6898265817498626, 0.73787492796, 0.6127050837311262, 0, 7900, 13, 6, 20, 0]
  - [80, 1.6898265817498626, 0.7070761150113924, 0.6132116574483742, 0, 8000, 13, 6, 20, 0]
  - [81, 1.6898265817498626, 0.6498675214616181, 0.5537840065158639, 0, 8112, 13, 6, 20, 0]
  - [82, 1.6898265817498626, 0.6698810499638761, 0.6093192331227386, 0, 8200, 13, 6, 20, 0]
  - [83, 1.6898265817498626, 0.7295538340603075, 0.6077654278489893, 0, 8300, 9, 6, 20, 0]
  - [84, 1.6898265817498626, 0.7618864838768505, 0.593128226354616, 0, 8400, 11, 6, 20, 0]
  - [85, 1.6898265817498626, 0.7490734729166548, 0.5987108401078737, 0, 8500, 12, 6, 20, 0]
  - [86, 1.6898265817498626, 0.6294866572997008, 0.5770814380575522, 0, 8600, 11, 6, 20, 0]
  - [87, 1.6898265817498626, 0.609001880779108, 0.4765586312186938, 0, 8700, 10, 6, 20, 0]
  - [88, 1.6898265817498626, 0.6087046950217924, 0.5634740421084934, 0, 8800, 11, 6, 20, 0]
  - [89, 1.6898265817498626, 0.7708958975152173, 0.5957569732091573, 0, 8903, 12, 6, 20, 0]
  - [90, 1.6898265817498626, 0.6597017700788536, 0.599701346997751, 0, 9000, 11, 6, 20, 0]
  - [91, 1.6898265817498626, 0.652096974884409, 0.5709282652742849, 0, 9100, 15, 6, 20, 0]
  - [92, 1.6898265817498626, 0.5970311736245946, 0.4644310532766876, 0, 9200, 11, 6, 20, 0]
  - [93, 1.6898265817498626, 0.740015773986599, 0.5809444590478408, 0, 9300, 12, 6, 20, 0]
  - [94, 1.6898265817498626, 0.8141924366539675, 0.6306434835029376, 0, 9400, 15, 6, 20, 0]
  - [95, 1.6898265817498626, 0.6822863172449134, 0.5850040799757906, 0, 9509, 12, 6, 20, 0]
  - [96, 1.6898265817498626, 0.7001934747001762, 0.5922624532247617, 0, 9600, 12, 6, 20.01, 0.01]
  - [97, 1.6898265817498626, 0.7174252564577515, 0.6230634545948842, 0, 9700, 11, 6, 20, 0]
  - [98, 1.6898265817498626, 0.8728356092104008, 0.6445835362225911, 0, 9800, 11, 6, 20, 0]
  - [99, 1.6898265817498626, 0.8850970919882135, 0.6430391349275302, 0, 9900, 12, 6, 20, 0]
# checksum 0a9425daaee9ba50
