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

rng: 4243085599054974251 11414282843624112906 6422105421800985548 11804924513346227171 10967022511203890224 18201538023276072339 10848622113799917058 3796896926455502632 4504412561177257774 16462828272126442432 16659291453198061916 594448245635965151 16052295317239199326 4293479516505230736 9060990863786945736 6069949382643558394 12757739453757606263 5100575603168306048 13798041448256916986 7446566257946147172 7500017282706493053 2938500272623231700 5558389674006571051 14802687641689242665 1791931683873904873 8289189654931575370 18147420224774641704 9855372331545075754 1501872118481546459 8482431872155431266 17218442804913567266 17831072739243422357 15899003879201284028 13235607565945171082 8356030556048783843 1799340138547700159 2183817061777304294 1882776097606464818 5195454176720077490 16764174938796355931 14520302736515532390 9942195908069637534 9261961617125376458 16797245446443526508 5372472113253346015 8954943198720625866 9736007086308271791 13876025565045766099 3359407834686222993 12072884936697719785 4078151897808270099 6960821440589833815 15862832272283491546 1411469748166146988 10780298390446934945 17990397697559499701 7166592874457330105 11386182749667037697 3502374957155700656 3967024801516006802 4381217887103656557 9677103591999368856 17793840346994237119 18057310584448597552 5584896134859503851 6478706709150017144 4705381658624299102 15259062884378554889 8262149388984401945 17775692372613976139 4556632191643607058 6440644395989269738 6358746993836330597 63225786198484823 17413639650961973162 2269269795550948246 15973728540142939243 1303235883346667313 11391081882542719383 3655872097938588715 7757389989129058225 2760174599614404696 6387242323076010959 4729309783755504587 4361498602402885710 7469409126817752973 1401844548765911683 17988017844289315496 5979244134465161764 7429924736018397743 10594667119431782001 5571560047196895404 4680310893397912480 17225061944404771687 4974925832848221176 6284303904183436103 630798536235762852 14301466099932139969 13423187971760985929 4382443194609167998 3955471045184692104 4481305365652801875 6667534068105516716 10522984403136250683 6934998788783954726 8306777933613940976 8081726473668677807 10457865400507836203 16037847547705923177 3331116041068838060 16818284440183646874 17782052449674328751 11419662330644238446 7132554613787714161 18346136972897358758 12346776380631021747 5538534624524026078 9629090120327831683 3049316392719674876 13006876508042116779 12427559211256500142 12142834483976039214 6260988898113323897 14069174151826977290 16691788968992484470 1332883047073505983 890475535839452449 4395048113840319509 1635694892524360623 11662494586347081928 11657680051183854054 11301298242031748341 4397381877916381678 1903894200252934998 2710723038399980101 14755873686093584045 5073630857563299201 406718333135115874 9904312092020670924 14197628233149261780 14680760214724825656 3230167167990070924 17993368980611533003 7664997644130411131 14489013126406956053 6730375187497078427 7289470881970553257 16983447046685821284 3678730915523046199 16602545845577816215 7961681381551070461 1307996410027426105 16196498044116840103 17841935397108735739 13039387360882512400 8249767628553560727 16417856215629572317 11017083827144461719 4245199133011218065 5389525526298968362 8681618796904072630 7052314895829600236 3662274181065901749 7153740314169187529 14978944352953895711 9760248617837807716 582275207538779658 16540846286995628702 6048085490210743242 6598166302307021088 3481313913683175713 1462379056475524198 9608235081865335054 14356220316296403579 15321938561754612136 10319111150199776591 6013293770498587223 2687557479498539422 6385861177379035697 18016364124406662225 6900190106266021542 5721230088186055940 16828205830374645550 17680250423672490592 1730705087730568671 9879466045919900326 7985251513153431751 5771734322010168935 11542198038570328766 15196755399709289927 1039408270711070177 6023597224144793180 13845477957315903430 13440608041459834782 9692026531734709485 16720521061200294256 5173593101965795558 6977162373483631130 6829172880414707409 17521074889132456493 8381320701096152464 13240584099506160286 3380487949635389716 11513092042067123223 6321158931867674290 16303371769397146013 16389623541532711359 17667641835099566639 2247131751634338649 16803690545896653301 8761632492389308551 4103332706410563030 846815448434586201 17058231075504521259 16126875455907104660 1507911549005820533 7318508298913311425 12933612747282770435 8956407585883680989 12170703826059531721 2611573183555092569 9205028385438551508 14291751085833437171 6201683125649254575 3966321462013429991 13987721209429247040 15542477508378211462 13778812566477199527 8501287358415629984 15792147570375463490 2203301203521758480 291724988225162978 5985828178178819630 9574239832050090222 13644262784749601818 17312908088723479749 15992394566081398364 10740686053651767705 6116031063960491657 11454590567335062250 1315810027068529150 13301451137679637663 10487223303346649911 13336354585227361146 1421763899341941388 15850357117762514331 3513584708899125308 584431842595634899 13424662763388502424 16006719807287303516 631774169275005664 6622756070771813970 12465770132109208713 13223040131089797784 15651094441462814827 17972160980798810057 7739335849016449133 3933402864092341242 5677258085854669821 15486465486336108296 5815392794972059770 12761568685447760061 6388403014624598355 9098303657648809280 3929968176084695547 3424622106989225045 12278234555915480617 928940361482473900 11409369188767498493 16202632945969285888 9668964620299402014 13882553560999049083 9656155983600665043 544198352398185363 14074124396486818685 12976994852766451019 8939819551702505898 16649722980107715752 13545333730223932861 5506659969142193547 10683137269986278978 8889917750826784312 6022176574110276737 1520944931869986609 8903333171359176138 10643910649882801124 3326651989705631071 15380242925341142194 704591896917149993 5984096228471519013 2593857396478753795 13247592946832353185 12976012706923507810 933758524352828984 9128498562350313125 10618947963244113138 6236241209834588219 6995821909089603154 15085295834423877235 8813617562252835556 1903298432632925837 4617206399728420047 9903017247426688915 14132384737556803828 3188906700180786159 12463267749010500316 7621473886487312300 8056011751650405556 10177591650416989379 5412782299105668342 12924794881433013794 15327635272087772651 266
next_genome_id: 10100
next_species_id: 47
threshold: 6
innovations:
  next_node: 14
  next_innovation: 25
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 7, 10], [1, 11, 19], [2, 5, 2], [2, 6, 7], [2, 13, 23], [3, 5, 3], [3, 6, 8], [3, 10, 16], [4, 5, 4], [4, 6, 9], [4, 12, 21], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 18], [10, 6, 17], [11, 5, 20], [12, 5, 22], [13, 5, 24]]
  splits: [[0, 5, 9], [0, 6, 8], [1, 5, 11], [1, 6, 7], [2, 5, 13], [3, 6, 10], [4, 5, 12]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.37966419130966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.347377059786543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.803218770287803, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.785023004865369, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02969636450829194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3990861835538414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5737926519716934, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41655788297376567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.347377059786543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5961485120488021, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5650281681219105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.785023004865369, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30073884763325326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7484308052091052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03594065731954321, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.206987881896122, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.347377059786543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0088828149394544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5234018999580874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2296382861525954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1953476823645461, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7484308052091052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8437959796185655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9922998893013177, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35640623205564403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2263784775096962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0027075099967361904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4686464810435647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.366818775520549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.748322425960035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18298077888427458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11912710698325335, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.99961581534147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42797557886375726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2599030040311288, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5495754062559676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.82624152985885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.366818775520549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.547273295950323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4571843614154801, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11912710698325335, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.99961581534147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42797557886375726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2599030040311288, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5765584571940152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.921447188825992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7447790118008881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.999579545772874, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.903241520335608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.347377059786543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0088828149394544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5650281681219105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.785023004865369, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7484308052091052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03594065731954321, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0099570991387283, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4402438950658471, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06950114852896322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.547273295950323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0016084394103641209, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11912710698325335, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.903241520335608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09648404542906291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.302013800469017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7447790118008881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3990861835538414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.903241520335608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.735372019489654, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.05420997522985782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.906958242127434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.845493906852353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.930123837897262, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0326862584190355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25002184371215447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1054368993195303, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6928064636228546, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4030982714839999, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8719584977663491, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35362901193912943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08671907737488334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2357039875583828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8846859356359438, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9866860597550433, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9475357320627926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.262866929127272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.058140350648154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03410614304326909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6763720748190367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7484308052091052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03594065731954321, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9866860597550433, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44854741916817986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.532589675477885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.930123837897262, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0326862584190355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30073884763325326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3990861835538414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8846859356359438, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.206987881896122, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.567953825334796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.197077386137542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37561749452083976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7020879314328295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.197077386137542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7447790118008881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3990861835538414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.903241520335608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8380192683285292, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.197077386137542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37498941962878113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3990861835538414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9699127772496399, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5765584571940152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5477024893808518, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11740520163508397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5716076937407486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11912710698325335, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.99961581534147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45967263324586904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.568740642456432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7317845463715726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.197077386137542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5384602218656054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4649280315327538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7965943434970584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.58854265526586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3727405674934323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0088828149394544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.366818775520549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5501620490828691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7484308052091052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16149047490501534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2599030040311288, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5765584571940152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.568740642456432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.197077386137542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05727371723517782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3990861835538414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0757027988332886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.298765279552823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2023449984481274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08671907737488334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2637928810047224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8694359510365411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5495754062559676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.212742510015598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6216964442156279, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.547273295950323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7452456386312991, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11912710698325335, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.842145481020761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08866145839507245, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2599030040311288, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.568740642456432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.197077386137542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.687546340379618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.37966419130966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2023449984481274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18108985357018653, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5765584571940152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.568740642456432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.262866929127272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.79434051170169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2734234749921416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4293877173537826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07981643113621767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5765584571940152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.568740642456432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.221670594427465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.1102490923446116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.785023004865369, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31060582045567986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03594065731954321, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2256685470888895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9569147347078655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26061378563745546, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1672980368986776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2039878550060047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.568740642456432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.197077386137542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30073884763325326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3990861835538414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34769068167205874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4827588974287533, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.407781951554974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4170429573979008, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3990861835538414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3256679367875034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.221402654016323, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8207392392076802, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.871758437959955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5650281681219105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.785023004865369, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1313046269981381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7484308052091052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18561925467968576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3344221169907753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9922998893013177, enabled: true}
  - id: 10032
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
      - {innovation: 0, source: 0, target: 5, weight: 0.347377059786543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5091029743534166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20379936469581494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37591446217663027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2732443917955725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0865425592512246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3777675934049003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23877945310947157, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19737171790527577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.138289539058784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20379936469581494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.634394207027153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2732443917955725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03976910238070963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1433035463382516, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.347377059786543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4508082138982865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20379936469581494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37591446217663027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2621249129762364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3561468094005769, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03976910238070963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3552483365207695, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3161513342046436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7582285655252721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2963681891347263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45225413974402684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3003890432673941, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7882926618482007, enabled: true}
  - id: 10036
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
      - {innovation: 0, source: 0, target: 5, weight: 0.347377059786543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8026435308489348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5816861731459024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20379936469581494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8746896194542388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9927482653645119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1168802726096714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3777675934049003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23877945310947157, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8450246092091456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7582285655252721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5903171006962915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3553675472692441, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7864565166534768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3561468094005769, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21393415818009076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03976910238070963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4239997982738666, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44854741916817986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5149564780232582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2843440648784183, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6643793946213272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2621249129762364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6407775488212495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1350511632355209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.6232326193094666, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.057138262083739566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4508082138982865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4046581236851385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7588588671110844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2346579895385759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0144696190698983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21418095169578766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9772901618501725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.940511785183608, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9953590884798832, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.002352076710345933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9422773832324245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0221933902795515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38166433314094683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4120326685192044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7882926618482007, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7761976364166896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4508082138982865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4046581236851385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.704896604060177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9365822088109226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0144696190698983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21418095169578766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9772901618501725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8853577671475346, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.866479514649225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5357624759474763, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5162891725755125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.018637875646794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38166433314094683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8303998884625047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8285841220349552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7882926618482007, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6220582017349194, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44100190629436614, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6243844150094842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6673648553240485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2346579895385759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8369596310357266, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8303998884625047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18125528772260358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7882926618482007, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3560677453112131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.002339763705636322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9422773832324245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5557257635300084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.682148503980716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38166433314094683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2058873581242264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9016380211697852, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1924666494020635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7655020829557858, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5689581949014095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8026435308489348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6120211358878835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.28073442649963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5002964247198386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9416104782763168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5743126531414648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34197839744373926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9772901618501725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.087145141365672, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6344210312586929, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.502114980313396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5044668482222874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5557257635300084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2809191622366518, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5856362730908704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2413725974061522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7719214463138955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9772901618501725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2599030040311288, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44854741916817986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5149564780232582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2433567867291302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.318421827433294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2621249129762364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3561468094005769, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1350511632355209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.103247676353315, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5915794247557755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.002352076710345933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.064533645008397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0221933902795515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.704896604060177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38166433314094683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2143106813406197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21418095169578766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9772901618501725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5183788058836141, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9058172308858764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4508082138982865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2902816949744897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0933518362030545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2621249129762364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.785647598900904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03976910238070963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.553958540359397, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.866479514649225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2329776095623606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9422773832324245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.865209467065413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7641052863379465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9658901353805365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9551849567597959, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6960392895237036, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.057138262083739566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42311287111017337, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4046581236851385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9530375287396302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2346579895385759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0144696190698983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21418095169578766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9772901618501725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8853577671475346, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.866479514649225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.002352076710345933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9422773832324245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8230853558365259, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38166433314094683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5568598014849495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.624424344769097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7882926618482007, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.866479514649225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.002352076710345933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2930495737620054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8094814067019236, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8303998884625047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.504036153623241, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7882926618482007, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3872837864712619, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5091029743534166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20379936469581494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37591446217663027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2732443917955725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0865425592512246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021523191761254112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23877945310947157, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.057138262083739566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10637936859090469, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8276976274307493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.052931846255993786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.704896604060177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2346579895385759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2732443917955725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0865425592512246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3777675934049003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23877945310947157, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3161513342046436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7582285655252721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2963681891347263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9263125743562797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34770493156673976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0144696190698983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21418095169578766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2863538564899475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2599030040311288, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44854741916817986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.002352076710345933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0221933902795515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1912251367985252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5066976530803794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11424523463502978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1350511632355209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7882926618482007, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.314512069439426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.002352076710345933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.864356555895926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0221933902795515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2621249129762364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3561468094005769, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4120326685192044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7337775841904669, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44854741916817986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7582285655252721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2963681891347263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2065220404630455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45225413974402684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3561468094005769, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2863538564899475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.103247676353315, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.057138262083739566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4508082138982865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4046581236851385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.704896604060177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49954212893003047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0144696190698983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3521223541845221, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9772901618501725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1723262446802243, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.866479514649225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4508082138982865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1278539750755645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0933518362030545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6075321108183254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8303998884625047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4120326685192044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6970875129892875, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.057138262083739566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2841728842608342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4046581236851385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065890761356705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3592127234768745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0144696190698983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21418095169578766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9772901618501725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8853577671475346, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.866479514649225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.002339763705636322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0221933902795515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0467124791423696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38166433314094683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2058873581242264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03744946928012849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0403168628138797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2599030040311288, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.057138262083739566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4508082138982865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.666189836472029, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.150213841289215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0817021016078967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0144696190698983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21418095169578766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03976910238070963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6970875129892875, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.347377059786543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5091029743534166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20379936469581494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07256693911422196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0807636820129536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1832579376208656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3777675934049003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23877945310947157, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47354229942110515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5149564780232582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.742760318115062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2433567867291302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1912251367985252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5684968553966888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3561468094005769, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03976910238070963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5027959022246908, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.866479514649225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.002352076710345933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.045182135554609, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0221933902795515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7366929812585723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38166433314094683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3213551631560059, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2599030040311288, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30754395830977466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4508082138982865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4046581236851385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.704896604060177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5597139953114507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6923023234753194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24421893155862182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9772901618501725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7150671479025184, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9881400683107531, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7582285655252721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2963681891347263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7366929812585723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45225413974402684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5574918212607978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12503395215974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1350511632355209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2599030040311288, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.347377059786543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5091029743534166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5681946646983526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7366929812585723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3346363237591049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2732443917955725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0865425592512246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.087785267164244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23759769390975763, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09868019319994722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.002339763705636322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.9598437622205376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5557257635300084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38166433314094683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4130929152190017, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2663999895059216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9772901618501725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7882926618482007, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11970005192363364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.524168316026458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6763720748190367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2732443917955725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0865425592512246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20785004996168668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8226686590120987, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7048910946923719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3702134222003971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5410712146522798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22173770858566053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7484308052091052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8932925243528697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8144966431378019, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23877945310947157, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11970005192363364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3556807727017526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35981716323630697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9224047752199116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6763720748190367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8973932876185515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0865425592512246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20785004996168668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4243794803517445, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21879227330033937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2844992747068371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3774104612903635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.409596321973077, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9132619007753204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3667029370741468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.441018848986312, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20785004996168668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.029250338260592, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11970005192363364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5410712146522798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6763720748190367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3406450547418167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7173151419052513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8144966431378019, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8226686590120987, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3702134222003971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.289223034094346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5410712146522798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22173770858566053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7484308052091052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3753473191600358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1486015423732313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23877945310947157, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.467340281738722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.060321466613291186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.524168316026458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7466884996865562, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7484308052091052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7520456399791102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20785004996168668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28037073348769576, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0317449778488777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7705484511874778, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.524168316026458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0793792070023396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6763720748190367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2732443917955725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0680182077640501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9693370662225975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8226686590120987, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1446917480924585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3702134222003971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7917556154964984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22173770858566053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3257506290493973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3753473191600358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8144966431378019, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23877945310947157, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11970005192363364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.42280639313857216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6763720748190367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3316104739978643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3665829340846933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20785004996168668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8226686590120987, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5838372479667555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9304143413396311, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.84725302016901, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22173770858566053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7484308052091052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.453141743567591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8144966431378019, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23877945310947157, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11970005192363364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.738805913386165, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.981418257179885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6763720748190367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5968924048720397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0865425592512246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20785004996168668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8226686590120987, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11970005192363364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5410712146522798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22173770858566053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.222301631117535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0865425592512246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20785004996168668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8226686590120987, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3702134222003971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1861655140700298, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5410712146522798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8384269509303757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22173770858566053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7484308052091052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3753473191600358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8144966431378019, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47419826734059534, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11970005192363364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.383933768404729, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6763720748190367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2732443917955725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0865425592512246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.405329199567118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8226686590120987, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11970005192363364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.664589052167264, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1991866435986935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6763720748190367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2732443917955725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2363772113314666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8144966431378019, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8226686590120987, enabled: true}
  - id: 10088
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
      - {innovation: 0, source: 0, target: 5, weight: 3.062369129679684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5917536931160494, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6218260760983663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3495854643290843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22173770858566053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7484308052091052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3753473191600358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21909576979576112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8226686590120987, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11970005192363364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0320098617583702, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5410712146522798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6763720748190367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7484308052091052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0865425592512246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8144966431378019, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3668469238049283, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1660892588840661, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.524168316026458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6763720748190367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1573772742883883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3077525430772765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20785004996168668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9363239181759102, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11970005192363364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.524168316026458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8108751563793808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6763720748190367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2732443917955725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0865425592512246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20785004996168668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5170504291982895, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0563260538648738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11970005192363364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5410712146522798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28243288272110356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7484308052091052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9745948823685517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20785004996168668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23877945310947157, enabled: true}
  - id: 10093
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
      - {innovation: 0, source: 0, target: 5, weight: 2.0055103468284665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3702134222003971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5410712146522798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22173770858566053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9310553252019012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6757094486014066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20785004996168668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38280695555985855, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0290680252259365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3702134222003971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5410712146522798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.554060153267005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22173770858566053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6721315481421481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3792955643921934, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8144966431378019, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8226686590120987, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9154571098163606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.958776828844941, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5410712146522798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31497708800398455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0170159782831132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3753473191600358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7608097488178123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23877945310947157, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11970005192363364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1233171193357463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.524168316026458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8125641508925083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6763720748190367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2008633664251676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8427591830500343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3486759903893861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8226686590120987, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0045287796601996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11970005192363364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.524168316026458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6763720748190367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2732443917955725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9761058359367265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20785004996168668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8226686590120987, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6449551264105758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.135447337978236, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22173770858566053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7484308052091052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6049857598919817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10844995623194298, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23877945310947157, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11970005192363364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.524168316026458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32435055797793017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9784598338300712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0865425592512246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2076390818633957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8226686590120987, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 2
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10073, 10076, 10077, 10080, 10082, 10084, 10085, 10088, 10089, 10091, 10092, 10093, 10094, 10095, 10098]
    representative:
      id: 9900
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.37966419130966, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 46
    best_fitness: 8.427146458830224
    last_improved: 99
    created: 99
    members: [10072, 10074, 10075, 10078, 10079, 10081, 10083, 10086, 10087, 10090, 10096, 10097, 10099]
    representative:
      id: 9927
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.11970005192363364, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.524168316026458, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6763720748190367, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2732443917955725, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0865425592512246, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.42797557886375726, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4219124018403887, enabled: true}
champion:
  fitness: 10
  generation: 2
  genome:
    id: 270
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.05185903155576965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1984728790716013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47867079891825615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11146429138599022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8158926752874283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6546373566970092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7490945635972295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09569883096438758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8044944701128085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29811270093073294, enabled: true}
history:
  - [0, 4.873992413111166, 0.10678396863275406, 0.6197969342562468, 0, 97, 1, 6, 10, 0]
  - [1, 4.873992413111166, 0.09933591248095887, 0.5262839714228373, 0, 100, 1, 6, 10, 0]
  - [2, 10, 0.4067068652888966, 1.2682867105662627, 0, 270, 1, 6, 10, 0]
  - [3, 10, 1.1254929113718461, 2.1360568398946977, 0, 300, 1, 6, 10, 0]
  - [4, 10, 1.504115128605517, 2.43732589945242, 0, 400, 1, 6, 10, 0]
  - [5, 10, 1.9522915730856867, 2.755392288093351, 0, 500, 1, 6, 10, 0]
  - [6, 10, 1.8020575761287443, 2.357452739914805, 0, 600, 1, 6, 10, 0]
  - [7, 10, 2.1454570689337897, 2.6658073085907072, 0, 700, 1, 6, 10, 0]
  - [8, 10, 2.276603028043173, 2.5221303753650197, 0, 800, 1, 6, 10, 0]
  - [9, 10, 2.337673663789131, 2.9942527586610574, 0, 900, 1, 6, 10, 0]
  - [10, 10, 2.5495264264244066, 2.937712825270903, 0, 1000, 2, 6, 10, 0]
  - [11, 10, 2.3172495106921374, 2.733493731628726, 0, 1100, 1, 6, 10, 0]
  - [12, 10, 1.9902817440674272, 2.632141288525758, 0, 1200, 2, 6, 10, 0]
  - [13, 10, 1.9469676556787683, 2.3179299006533878, 0, 1300, 2, 6, 10, 0]
  - [14, 10, 2.2937435920036284, 2.4007814373229133, 0, 1400, 2, 6, 10, 0]
  - [15, 10, 2.2605755477124045, 2.1588859239965545, 0, 1500, 2, 6, 10.01, 0.01]
  - [16, 10, 2.5452909133664146, 2.845922337425091, 0, 1600, 2, 6, 10, 0]
  - [17, 10, 2.218653974043672, 3.0013262882275145, 0, 1700, 3, 6, 10, 0]
  - [18, 10, 2.3106317877432283, 2.538190306682684, 0, 1800, 2, 6, 10, 0]
  - [19, 10, 2.257124892716692, 2.5158547594010137, 0, 1900, 2, 6, 10, 0]
  - [20, 10, 2.1876648055806367, 2.4513725257873316, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 2.130180028878426, 2.2158284802055923, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 2.118398999759936, 2.287389690233668, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 2.5910550606414886, 2.7854187772094865, 0, 2300, 2, 6, 10.01, 0.01]
  - [24, 10, 2.435472742207899, 2.5874826407432483, 0, 2400, 2, 6, 10, 0]
  - [25, 10, 2.272841471673763, 2.5455527996935974, 0, 2500, 1, 6, 10.01, 0.01]
  - [26, 10, 2.278196251535173, 2.6218873636065902, 0, 2600, 2, 6, 10, 0]
  - [27, 10, 2.9686343826005075, 3.1278097344763562, 0, 2700, 1, 6, 10.01, 0.01]
  - [28, 10, 1.884467209620987, 2.459282265901894, 0, 2800, 2, 6, 10, 0.03]
  - [29, 10, 2.2132392900812565, 2.467987242426413, 0, 2900, 2, 6, 9.92, 0.03]
  - [30, 10, 1.9790945874254084, 2.5328773737867687, 0, 3000, 3, 6, 10.05, 0.1]
  - [31, 10, 2.3258958426176166, 2.738255494407493, 0, 3100, 2, 6, 9.3, 0.02]
  - [32, 10, 2.1133506789086587, 2.4519577347456925, 0, 3200, 2, 6, 9.56, 0.01]
  - [33, 10, 2.2084288685709654, 2.694223847660785, 0, 3300, 2, 6, 9.8, 0]
  - [34, 10, 2.2472228711371325, 2.7524836597223663, 0, 3400, 3, 6, 9.68, 0]
  - [35, 10, 2.678048179596118, 2.676828480804188, 0, 3500, 2, 6, 9.9, 0]
  - [36, 10, 2.320555392174585, 2.531191583300993, 0, 3600, 2, 6, 10, 0]
  - [37, 10, 2.493593090891456, 3.121024664027539, 0, 3701, 2, 6, 10, 0]
  - [38, 10, 2.9998443430734345, 3.1134895264065556, 0, 3800, 3, 6, 10, 0]
  - [39, 10, 1.9438751987579508, 2.8309718270716373, 0, 3900, 2, 6, 10, 0]
  - [40, 10, 1.3984721409071557, 2.4011818966066083, 0, 4000, 2, 6, 10, 0]
  - [41, 10, 1.9444033307552275, 2.415377381752942, 0, 4100, 2, 6, 10, 0]
  - [42, 10, 1.940405666255992, 2.488642734222686, 0, 4200, 2, 6, 10, 0]
  - [43, 10, 2.563662398493145, 2.8097940136948805, 0, 4300, 2, 6, 10, 0]
  - [44, 10, 2.3324043857502597, 2.6492041272383338, 0, 4400, 2, 6, 10, 0]
  - [45, 10, 2.2697405768974748, 2.7768884636770585, 0, 4500, 3, 6, 10, 0]
  - [46, 10, 2.381932985004632, 2.8789715658305806, 0, 4600, 2, 6, 10, 0]
  - [47, 10, 2.4515884939865735, 3.215469929648619, 0, 4700, 3, 6, 10, 0]
  - [48, 10, 2.257546251380109, 2.8289288310774623, 0, 4800, 3, 6, 10.01, 0.01]
  - [49, 10, 1.7442553848617277, 2.503433634967773, 0, 4900, 3, 6, 10, 0]
  - [50, 10, 2.079271229604796, 2.5589321533315266, 0, 5000, 3, 6, 10, 0]
  - [51, 10, 1.8269962527398615, 2.668211387076292, 0, 5100, 3, 6, 10, 0]
  - [52, 10, 2.5028932458809994, 3.1420071048081635, 0, 5200, 3, 6, 10, 0]
  - [53, 10, 2.582910327280102, 2.8963368150168947, 0, 5300, 3, 6, 10, 0]
  - [54, 10, 2.5429249269538987, 3.0963120858832927, 0, 5400, 3, 6, 10, 0]
  - [55, 10, 2.9857229612823977, 3.1975810961665383, 0, 5500, 4, 6, 10, 0]
  - [56, 10, 2.882952088946392, 3.098708778979516, 0, 5600, 5, 6, 10, 0]
  - [57, 10, 2.8266862254768177, 3.1053244606988804, 0, 5700, 5, 6, 10, 0]
  - [58, 10, 2.9227545990475328, 3.1668398182497657, 0, 5800, 7, 6, 10, 0]
  - [59, 10, 2.5319195291888748, 2.6227180171466804, 0, 5900, 7, 6, 10, 0]
  - [60, 10, 2.6776955682651375, 2.9882857751371326, 0, 6000, 6, 6, 10, 0]
  - [61, 10, 2.9692340844397394, 3.2240579477132423, 0, 6100, 6, 6, 10, 0]
  - [62, 10, 2.3105014849565446, 2.6247156776998763, 0, 6200, 5, 6, 10, 0]
  - [63, 10, 2.959315551567825, 2.787263982958327, 0, 6300, 5, 6, 10, 0]
  - [64, 10, 2.7067649643557146, 2.766309283152244, 0, 6400, 5, 6, 10, 0]
  - [65, 10, 2.741377576193528, 3.00798641587831, 0, 6500, 6, 6, 10.01, 0.01]
  - [66, 10, 2.5151264060672123, 3.0528788815082053, 0, 6600, 5, 6, 10, 0]
  - [67, 10, 2.811680011507487, 2.745700122687262, 0, 6700, 4, 6, 10, 0]
  - [68, 10, 2.82878447592432, 2.965827007039456, 0, 6800, 3, 6, 10, 0]
  - [69, 10, 3.2194076103509177, 2.763491831644114, 0, 6900, 5, 6, 10, 0]
  - [70, 10, 2.6176696531697172, 3.000212210773565, 0, 7000, 4, 6, 10, 0]
  - [71, 10, 2.2067950102200147, 2.8294994269580815, 0, 7100, 5, 6, 10.01, 0.01]
  - [72, 10, 2.790978120112611, 2.723278336482503, 0, 7200, 3, 6, 10.01, 0.01]
  - [73, 10, 2.807079082468415, 2.91523457356018, 0, 7300, 4, 6, 10, 0]
  - [74, 10, 2.428123597818931, 2.964144183264005, 0, 7400, 3, 6, 10, 0]
  - [75, 10, 3.0830303529605967, 3.150172279732302, 0, 7500, 3, 6, 10, 0]
  - [76, 10, 2.972804824597047, 3.2412004406805766, 0, 7600, 3, 6, 10, 0]
  - [77, 10, 3.3621257102604587, 3.3867262617538025, 0, 7700, 3, 6, 10, 0]
  - [78, 10, 3.173342874346562, 3.32631719680464, 0, 7800, 4, 6, 10, 0]
  - [79, 10, 3.3897176486797815, 3.059194170832458, 0, 7900, 3, 6, 10, 0]
  - [80, 10, 3.2775794124470137, 3.3874258033406384, 0, 8000, 4, 6, 10, 0]
  - [81, 10, 2.8235909314107817, 3.3086138774016987, 0, 8100, 5, 6, 10, 0]
  - [82, 10, 2.978892934442088, 3.4448371656085373, 0, 8200, 3, 6, 10, 0]
  - [83, 10, 3.137813912253274, 3.3279569171850065, 0, 8300, 5, 6, 10, 0]
  - [84, 10, 3.0761816466112153, 3.3427586910019547, 0, 8400, 4, 6, 10, 0]
  - [85, 10, 2.7602529822128554, 3.0231701766137196, 0, 8500, 3, 6, 10, 0]
  - [86, 10, 3.195142141868955, 3.422669204597702, 0, 8600, 2, 6, 10, 0]
  - [87, 10, 2.0331485965563285, 2.535583775470936, 0, 8700, 2, 6, 10, 0]
  - [88, 10, 2.5752209349683564, 3.025132050169659, 0, 8800, 2, 6, 10, 0]
  - [89, 10, 3.5768897997590097, 3.2696683130868736, 0, 8900, 2, 6, 10.01, 0.01]
  - [90, 10, 2.6340102715186386, 2.603567787518068, 0, 9000, 2, 6, 10, 0]
  - [91, 10, 2.467198796931435, 2.307139484455846, 0, 9100, 3, 6, 10, 0]
  - [92, 10, 2.571821006484868, 2.8018137989259695, 0, 9200, 3, 6, 10, 0]
  - [93, 10, 2.4791442662566947, 2.876592349672926, 0, 9300, 2, 6, 10, 0]
  - [94, 10, 2.489310086624683, 2.806823919579137, 0, 9400, 4, 6, 10.01, 0.01]
  - [95, 10, 1.8803790423684361, 2.356639247893799, 0, 9500, 4, 6, 10, 0]
  - [96, 10, 1.5972501102506345, 2.206438500677096, 0, 9623, 4, 6, 10, 0]
  - [97, 10, 2.446036711386335, 2.7390978650834077, 0, 9742, 3, 6, 10, 0]
  - [98, 10, 2.1029445831862406, 2.3092791104382235, 0, 9800, 2, 6, 10, 0]
  - [99, 10, 2.6353689209587516, 2.6995513688651953, 0, 9900, 3, 6, 10, 0]
# checksum fnv1a64 774ab259a5d57fc7
