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

rng: 3419481962585861928 10183440155325848966 8293078420927595936 11683254067260666847 10279914188959903872 15671614001416118024 2385566650954554175 14006459312449260419 9367277730665983700 164872866796328008 4696402710468408919 3409809526878762493 9913743139023569925 4204708353857862862 8099302037203426414 7697286565767871474 4754276116637702393 12589839049149699357 16782560848519723179 14364115311925411236 16370073564780906865 2736864649848931283 6407312739092189371 14355638427577242728 10602269361939777930 9607081291456620658 10036561339727292459 7672445105907718863 9859236901730020625 4496369688289293302 17813268106431205502 397692077890091250 12424915321727485789 8622968136185657410 9535895973236315725 6959033554980930000 16062184941150855726 11749457867298500683 8550353864339259827 4538258784938622432 347850530120464365 7935598902986785838 18390551526160364407 14715748778701710400 11864806696319767101 13642197762025737429 11130830749156352998 16699848766416461104 14221278308534449658 5478455217772254306 6833757330802325530 8143913465116636001 14777851325590816925 551143820295294034 15875868543629434083 13277475067237607833 2994750358143761469 14044405591322634614 15903440085710084560 6213034080987089612 11190753689883703202 17702110209506492526 4796755637411800899 11178260321049510079 15764431447685676607 3183955782988585557 5161404442278490377 3359584818669078599 10705001031270968179 295831038161088372 12384432552109824505 9050021056732767356 10662234796223715953 6856221393154810312 2368334482684702309 12496339342854508138 11590955649604973168 8927314550698126235 17934189494328853350 6936556670512337675 14293947068795697435 8117043647164399922 1945137951507153052 13018563983994869307 4652846766638788804 2340114620736873008 2837751212906391872 5306376816136652171 12882975270244628531 667387286842677252 3276703184991942144 4499153892005227327 14891283294708857109 1750160610589524492 12344201928207785121 12434909044458260465 2972309597579001338 7563328687438663425 8004647689567260135 15626371119885942605 13701300686073061111 13279425052652661523 11409580195499896763 1089916349863302311 3219777673804240667 14137700158417933123 6550445190971833522 15139249247695525914 17827249845872880299 16663250169470715407 2350924818886034452 13959967507416628227 946188544367304181 16838545603095082675 27444773566664344 9628017928611955843 17701163845294031872 2462543663019233579 14558163896754602532 9682852196319609653 17846596157796381190 4277115604948465769 13432239371273582747 3374185219825972906 349374163201248567 10837453911075167841 1361487640072936987 3427161919709840115 1077330774814559892 3532186070674632151 11245089812359562418 1608272574169147643 18400516098461116484 4449975656960447895 15560420680761701529 986079805918500556 783910854240492753 11448145927622533682 2960209046226568232 811917258420229346 333101414846145221 16727812402929034263 13166422568601892139 4746102355538459924 8471473405122615899 13883052215192795486 8831704912058856514 16320275553614977475 2551914220628428606 4242616407371015351 6045236242772362652 4499340493345781605 10111851602771731511 4411051010759904041 2930865009490004824 14613228872774564287 15574250303589333722 10442399413536138544 1267647894702923585 15572715202915071091 1333062539346307823 5723040971300131550 18434108808438678477 4749519430565934826 12700563826793715747 9244626295908304564 425887513897692252 3083993687639075270 2788627621472599608 1033706178128220597 6120930805833420182 16180052597792323937 11031833620188889821 3445260062013496715 11093444680808761078 5887795737309281295 16923899661078923870 11020788348046335396 3175877515177309180 9407615044780804268 780739990797160995 8507777535723554162 6868583985193440847 8101743374196973099 14423152698513016360 15996562257810118736 13462460813688082476 14510534345639174571 9345759790404348513 1685217903172552664 16104796718249182563 1606565976136242422 14557448591449609281 18205468749482913215 4001331877661656589 10475522447653690217 819247934326206966 8771217422060748681 7250431539758599370 5577615066357963147 8276823627579937959 11722541734165353435 14220324444095679811 16794814690336865012 7795511648162162713 6078251809503904818 4131571802562320119 4122400078866252941 75996158369780162 1060348257124130139 9405661297095775104 15992203331582432128 15112885609990390440 5129220296533997025 5522133313420828534 13897358808247080141 13347819416508271607 7572740481537787829 4719400874580230243 13723344171379194901 1473733277864522507 9197928727240405027 5618227877367110976 5053477546073797881 7374175409679970376 4923836254520185128 541626832347067479 9047943045550108555 17797227150439081608 6571220793465832052 17547665581800197287 13773011767350620495 9997922853170786 11338807896625500582 15053974516095397305 13841379279000655871 13456021105466491991 8590140585502558508 1444349937094580240 4717796911258228580 13808490373685977628 7162868018076780178 2416475071949977069 11524081608243175900 14497715978818049417 6989842375723051702 8929364545873127588 12993012426175450738 1042767675589422462 11502604047842731632 11227867312706142805 10875551749828555834 13632124532333543672 4702304364903122052 16784972905028355737 10101299477471745591 1394868666602960038 8511048095526925651 1326065094958873772 4299571278026754449 18289696169719231451 2470605405537765492 12765828108961001182 4946441678597097222 14588639154368645434 13127086105601109837 9598955548041269841 219824570068133581 2553338457381307109 14184517531940326236 1234690522571622953 12880048557983165767 12795878547502311908 14293200677007083812 7473210387688067995 14551636220262183564 12934954706768604389 5562515158267002036 7502527847847000035 7703851898432062311 17701133832174385784 13724296296157132937 6495287160567909797 18350154395695373 14799341382937646311 240920790873629502 14890439545757468225 16602445499027615624 6194206589604526850 10052119690159373024 7740990811872774506 8994401495372147322 6175553121940387555 14350725241362646501 15843708747492382364 1603422614591366592 11322482772246545083 6706791631436400787 16592441540459892172 2059590983835192913 15088337802769485632 18178903333737371990 5343661453066974644 16498240158407572472 195190392395047320 17918074660260051788 12090154663402515732 11444683144580411634 14646387885436976355 950909308440308462 9036510337168096054 18190875672301350443 83
next_genome_id: 10000
next_species_id: 163
threshold: 6
innovations:
  next_node: 16
  next_innovation: 34
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 13, 28], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 15, 32], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 11, 24], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 10, 22], [3, 14, 30], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 12, 26], [9, 6, 21], [10, 5, 23], [11, 5, 25], [12, 5, 27], [13, 5, 29], [14, 6, 31], [15, 7, 33]]
  splits: [[0, 5, 13], [1, 7, 15], [2, 5, 11], [3, 5, 10], [3, 6, 14], [4, 5, 12], [4, 6, 9]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2747080569353444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8485968085985722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5590513960248047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.668527702058913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6729838907487724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6492511665255964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1597404638207687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2940702065646935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.897703015621631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11082082355574412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4086078198862864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10939922479145398, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3219540434204486, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2929044427440408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8903049300311672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5450189004607355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2212040000243365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5926297049045384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14989903168023427, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7281944978413222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8549492231124245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13021521185623813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14579129836177618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6729838907487724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4667348267642024, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8759397128486555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5978613849489158, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7483692661962151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35263655987567055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4002000673883537, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7061042333397094, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0261635414001653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.242854637670934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6641556013738943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24830004963333013, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8538383230960748, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3063708733333959, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9120019448373968, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.48790014718068586, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2747080569353444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8485968085985722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5590513960248047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.668527702058913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6729838907487724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5769207688808153, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1597404638207687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2940702065646935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.897703015621631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11082082355574412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4086078198862864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26533073883946046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1572471231083004, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2929044427440408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6980657455960029, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.8581152115124486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6035546722677053, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5926297049045384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20494019433872324, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7281944978413222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8549492231124245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13021521185623813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14579129836177618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6729838907487724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4386916643988228, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2303920801989436, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5459792410607753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7483692661962151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2985328454356726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4002000673883537, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6569746629322588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18491781165201493, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7577723229059803, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6641556013738943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24830004963333013, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8538383230960748, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0536947588337726, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.48790014718068586, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2747080569353444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8485968085985722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.697489550454981, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8310754764192221, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.311347935519092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5319048053361372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36250255871067205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2940702065646935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.897703015621631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15394025686830531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4086078198862864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3134256802909257, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8353961482945647, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0050443244165999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4646877876162874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7847914026152161, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2212040000243365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5926297049045384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18460467451457563, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7121364433886073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.338285500520467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.697489550454981, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4606305254562655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9656819039078846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6492511665255964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6403661212593514, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5459792410607753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.259365254517738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.687630215496941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4086078198862864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6569746629322588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0178079577045565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.045007938964769, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6641556013738943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5450189004607355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8538383230960748, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09798171313888038, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3324957927553247, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2747080569353444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8485968085985722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.533905656064436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5844194161917153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2008576736551912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6492511665255964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4152139087655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2940702065646935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.897703015621631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15394025686830531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4086078198862864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26533073883946046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0178079577045565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0050443244165999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8903049300311672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5450189004607355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2212040000243365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5926297049045384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18460467451457563, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2995747772834116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0078719631348632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.697489550454981, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.205506376966709, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2008576736551912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18798782787022905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4152139087655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20617589918046253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.259365254517738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15394025686830531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4086078198862864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6569746629322588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0261635414001653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7577723229059803, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6641556013738943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5450189004607355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8538383230960748, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5926297049045384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9577097219483038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5196113478848621, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.111450040227719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4375545897438046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.697489550454981, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7259880467201297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2008576736551912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6492511665255964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4152139087655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2940702065646935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.897703015621631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07145354992592602, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4086078198862864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26533073883946046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0178079577045565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0050443244165999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8903049300311672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.547456050612593, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08119539042714577, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5926297049045384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47974978696182685, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7281944978413222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21789226767585723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6101494313824478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7602883556629567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1718096274007888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6492511665255964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4152139087655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2940702065646935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.897703015621631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11082082355574412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4086078198862864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7434941683790539, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0178079577045565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0050443244165999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6641556013738943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7931434708741285, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14822927253759732, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0536947588337726, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.48790014718068586, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5558965542704364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6064432346950179, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13021521185623813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.29653425462146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6729838907487724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18798782787022905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2923489634336949, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5459792410607753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.259365254517738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2985328454356726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04589257769366939, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08112560203289165, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0261635414001653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7577723229059803, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3459548333525806, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2706842487499131, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8538383230960748, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5074797875837096, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.48790014718068586, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2747080569353444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8485968085985722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.697489550454981, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.013559572697651179, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.842262653061886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6492511665255964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8170299296748305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2940702065646935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.360135374047444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11082082355574412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8687951746697715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26533073883946046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.085921089699973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0050443244165999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34766634022391196, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5450189004607355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14822927253759732, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5926297049045384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6317349677296593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14989903168023427, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7879914538555368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5780870231273652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.399973716410436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4895861499621137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.793938162839848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5728440134632151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18253551930904266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7879914538555368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5780870231273652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4908854946731624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.4294927692245474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8082476900304782, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.560538823905045, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8401578994738583, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.793938162839848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5232219957490782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1753697909998172, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8808333990557462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8688836454161541, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1690526493011015, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41057816535144376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7855835033064731, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28144215332355876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.067725797294045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3008416927573977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3114025616466578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9105991132921742, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.331218797950296, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2902146826917338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7191072540184235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.362995062350433, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.162438823798783, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4523920873419247, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5232219957490782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8808333990557462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8688836454161541, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1690526493011015, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7844132933042148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5447548069694057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28144215332355876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.067725797294045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21121925370608313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3114025616466578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0120843848169097, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.331218797950296, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2902146826917338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7191072540184235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.362995062350433, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.871467928074528, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4523920873419247, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1307400759921948, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7905552611045615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8688836454161541, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7879914538555368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45622752260761323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5447548069694057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28144215332355876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.399973716410436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.910826108203084, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08185671860536231, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2308679457581937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2902146826917338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7191072540184235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.171154159688662, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.162438823798783, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0828036553600261, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5232219957490782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8808333990557462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0302198344214057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7858926298440707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4787321410137715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41057816535144376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9086207206209631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28144215332355876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.067725797294045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1555145622409949, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17503162947987827, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38097631728073433, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.584189115317102, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.362641446012204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6462334104674271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.362995062350433, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.162438823798783, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07223281793568476, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3484986938590638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3538332394433189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6143588882037483, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4895861499621137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.512968488791475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5232219957490782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9460436472762991, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1955280241624155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8688836454161541, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1690526493011015, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41057816535144376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5447548069694057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28144215332355876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.067725797294045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7551976863963712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08185671860536231, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3114025616466578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9105991132921742, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.331218797950296, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5889257789423552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.599026701195267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.362995062350433, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.162438823798783, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25218867505197906, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9654503390555267, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7071353206269415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8617363667068303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.961977724003182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3647301203988531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9704301198562316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5028112210862414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2170574950422524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.449252631602345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7784591903756282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7615070288856782, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0362816825552468, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6526938378267878, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7000153742274552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7640674324721062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3288792580155806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.961977724003182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9942723228394664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9269280361508094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9704301198562316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2348368227542528, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5451565525303217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.1190327637144435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22189141845429447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5695894160599918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0362816825552468, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3836385121609593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03543617461532808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9924550654410406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8617363667068303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.161466580570253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9942723228394664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42412772505884805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9149408577239533, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43324915749317183, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.200252667552485, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.334792174052507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.493633943777642, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7784591903756282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03931191085071095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7980138914742607, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3836385121609593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1208111791912014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4665964132450973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.961977724003182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3647301203988531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.465830657422255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5028112210862414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.108067066080362, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2170574950422524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6627263976159969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.493633943777642, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11367849031102839, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7615070288856782, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0362816825552468, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9654503390555267, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6765512176288897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7640674324721062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8617363667068303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.961977724003182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3647301203988531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9704301198562316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.623744303756151, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2170574950422524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20696684737311344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22189141845429447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.08409998399523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0362816825552468, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3408840822974564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9924550654410406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3288792580155806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7480964168333981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1888460519136705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.465830657422255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5028112210862414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5451565525303217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09767543309885807, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9131243392837223, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12097970120168867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5695894160599918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6556461363923403, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0292511268712576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9061624829708583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8617363667068303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1733286404907415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3647301203988531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9704301198562316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6337766726458471, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.57027157400256, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6522439177123676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9137405014474682, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.299136424708532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.086424641339209, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7281093121669457, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0362816825552468, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3836385121609593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04836018733312791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4568763601195065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8617363667068303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1206774283956653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3647301203988531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8657971829618867, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.872581823175189, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5028112210862414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6484557107624616, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.117922226482319, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7784591903756282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7615070288856782, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2278605344698181, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0292511268712576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2552918290460715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35715860884720874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.961977724003182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3647301203988531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0947297666957253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.28968443983524983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9794817196092055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0474190021322034, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.462960181092821, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9137405014474682, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.449252631602345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31394334485061437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5695894160599918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.957394355173153, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0292511268712576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9924550654410406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9196512006098845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1206774283956653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43541190862202406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0254646362058342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9794817196092055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9200325494560639, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2170574950422524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.493633943777642, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2668219136153058, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5695894160599918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0362816825552468, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1657754240711116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.605217186118885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2975205590412884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8617363667068303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.146695826618568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7092287972489586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1888460519136705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1528646171446573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6450948172782343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19911678397904975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.650670689351304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6575099493133056, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44742958356578566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.527068497171062, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7784591903756282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5695894160599918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9713289411990196, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9616084688562456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6423341161520132, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9924550654410406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7365094989401308, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5332348490179821, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7092287972489586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3647301203988531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.465830657422255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1867799365368324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7906138798970468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9175379084451885, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.188871193183461, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44742958356578566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.1190327637144435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7784591903756282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5695894160599918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6362424800971782, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1645349724959555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13771284094284447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9924550654410406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8617363667068303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5736451824649982, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.820899047239549, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0389192719020937, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7424688527611121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.465830657422255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8771018254929119, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3777537197193113, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5451565525303217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2779145103074723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.1190327637144435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.021821802962723735, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7615070288856782, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0362816825552468, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1657754240711116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.605217186118885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2975205590412884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8617363667068303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.319103046337876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7092287972489586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1888460519136705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1582632560617533, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36093213551302517, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2329115696066792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9175379084451885, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6575099493133056, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44742958356578566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.1190327637144435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07441162246112376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5695894160599918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23145804042231177, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.872855486155255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9924550654410406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8617363667068303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.961977724003182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3256241430448163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8899234054936396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0947297666957253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6374994690549476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.444149729336786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2170574950422524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5299933199651696, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7684837475847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.299136424708532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7784591903756282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5695894160599918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2278605344698181, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9654503390555267, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7071353206269415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2630948953590134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9769942469113404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3647301203988531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2979520402736215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1660914073820503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5028112210862414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0465480612859437, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2170574950422524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36106448074391156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.493633943777642, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2856676519593793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45626745331564417, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0362816825552468, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0348335547405183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7640674324721062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3288792580155806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.961977724003182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1888460519136705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7678979975514484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9704301198562316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2348368227542528, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5451565525303217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.8964784997849806, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1202356635483106, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5695894160599918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9047206746550045, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1657754240711116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0561920930818118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2975205590412884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8617363667068303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5332348490179821, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08489706525086349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5581415314099366, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4002570515917896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2329115696066792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2170574950422524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17184299413015458, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.8639351749522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7784591903756282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7024632663351861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.578654467098612, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6526938378267878, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6046104461957496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3983384241135566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2875697241254378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.31495459355203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9942723228394664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1888460519136705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7602215355482583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27582753507381663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3932775716997416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15510089158945306, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5451565525303217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5396026007653829, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.6761835231280733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22189141845429447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5695894160599918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0362816825552468, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8099149650171493, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.469944850043171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6947455114686171, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7185302075682078, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.961977724003182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3647301203988531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4427380964401635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7285624281412546, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38046863310277923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0915527804147631, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15510089158945306, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2170574950422524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.493633943777642, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7784591903756282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7615070288856782, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0362816825552468, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5113064763281625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.004005302003503741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2996388005200403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8617363667068303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.961977724003182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3647301203988531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7631005728312914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.020182812879633694, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5028112210862414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2170574950422524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.493633943777642, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7784591903756282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7615070288856782, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9520573731051785, enabled: true}
  - id: 9941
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9654503390555267, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6450156330487576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3983384241135566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.471058557167285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.735078802296835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3256241430448163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21399261930478003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0947297666957253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.872581823175189, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5028112210862414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.27907722610745944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8134750257503565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6326228083230836, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.299136424708532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16777419029909285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.299978216232973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0362816825552468, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9654503390555267, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.469944850043171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.006541449205836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8617363667068303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.061242391514433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7989611608617451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7974297131566943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5028112210862414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15510089158945306, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2170574950422524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.449252631602345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09983971346422249, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2718400379041057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0362816825552468, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3836385121609593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3983384241135566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8617363667068303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.820483440917629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3647301203988531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09586698196703969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5028112210862414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15510089158945306, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2170574950422524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5672322407745556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.449252631602345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7784591903756282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0361543995155331, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0362816825552468, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1657754240711116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1676159302015017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7071353206269415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8617363667068303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6070276699840285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7092287972489586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3647301203988531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7305217030206814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2329115696066792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9175379084451885, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.1190327637144435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9615284020680714, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5695894160599918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.578654467098612, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.436399295974714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18068227907478127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7566794997953643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7358429761954186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8349162636359082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9155243626936406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8894684402815574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7928184710451193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1564610079426509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25166278596001557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.830862655595679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8786361511115268, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.100446308529529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4518041408370645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5496299769388098, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1715540258403121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31607233727572337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3821215010757446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4486859627676574, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9354694385199718, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.436399295974714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18068227907478127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7566794997953643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7358429761954186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8349162636359082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9310879437152372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8894684402815574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7928184710451193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1339547235442809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5417040482908316, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.830862655595679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8786361511115268, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3472137466118483, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4518041408370645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.422506503091403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1715540258403121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3910708170300701, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3821215010757446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4486859627676574, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9354694385199718, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.436399295974714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18068227907478127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.828366428981255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7358429761954186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8349162636359082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9155243626936406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3719349820529927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.830166320281683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1564610079426509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25166278596001557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.830862655595679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8786361511115268, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9308066567236395, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4518041408370645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5496299769388098, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09820269764601378, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31607233727572337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3821215010757446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4486859627676574, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9354694385199718, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.93940220595959, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1051709057665946, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7566794997953643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7358429761954186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.168022486309652, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9155243626936406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8894684402815574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0575392458984103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5721735652240116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25166278596001557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.830862655595679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9904081854751302, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.100446308529529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4518041408370645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5496299769388098, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05882409775053457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34034555642106956, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3821215010757446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4486859627676574, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9354694385199718, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.483227203567641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34895535083478973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9172183651864843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.045292049589975354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3509041890975233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29683080856981814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.808256685845947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3535202734209607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.578762187672553, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5448807143606316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.679783151927174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.370383346976358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6866586803595154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2217632720001665, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.01139162377137587, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5186187551543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3854429882347197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3267464496535055, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0638813990339835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8329532092830094, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.207768077860256, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5448807143606316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.679783151927174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1980420648387218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9208404463312233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2217632720001665, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.01139162377137587, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3789565489141293, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.80759830354533, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7827777373484424, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7652152736229261, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.207768077860256, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.483227203567641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6993826634235059, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9172183651864843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6616184317842961, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9535430138813867, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.045292049589975354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3509041890975233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.01139162377137587, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.808256685845947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3535202734209607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.978415298056644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.578762187672553, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8107355708102477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5448807143606316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7799896719568475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1980420648387218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9208404463312233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2217632720001665, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24619104237738673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5186187551543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3854429882347197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6670716016993274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.207768077860256, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7460605868998982, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.679783151927174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1980420648387218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0667683176766984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4622182294250732, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12847336590304614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04211731938037945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.80932509108865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.01139162377137587, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.9442944951086876, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5186187551543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3854429882347197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9780188249104237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1498963635046535, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.2575957607877415, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5448807143606316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.679783151927174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1980420648387218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7657028727050126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9208404463312233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2217632720001665, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.01139162377137587, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5186187551543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3854429882347197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.627432700096273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8582260085371938, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.207768077860256, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40719615692837463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.236833442168673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1980420648387218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7814821841252758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47344059724630067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16674811348147273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21968308716795415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.249473554932214, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8796985288789967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.25746558426452, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5186187551543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8048380854450159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.1555313951850406, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4221145046108363, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5448807143606316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.679783151927174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8632816318447694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15984882313181564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2217632720001665, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.01139162377137587, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5186187551543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3535202734209607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.866973967664245, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4903347961012463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.679783151927174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34895535083478973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.215186935088336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3043945957521237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.045292049589975354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2217632720001665, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29683080856981814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1695569417684868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3535202734209607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.578762187672553, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5448807143606316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.679783151927174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1980420648387218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9208404463312233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5698983638477695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4862326229719696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.5201982914949497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5186187551543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4567190148451018, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.207768077860256, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.483227203567641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9004362024577164, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2744302887974657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.045292049589975354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3509041890975233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29683080856981814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.241057248730688, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.808256685845947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6328782197101546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.061778914100679705, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.0313563208692353, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.578762187672553, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.232254389514898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4752701500099837, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.679783151927174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1980420648387218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08713520731469337, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9208404463312233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2217632720001665, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.01853611557849448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7665407687069, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09229713817969776, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.207768077860256, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2483866575795295, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0862681697883798, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.679783151927174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1980420648387218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8534748704904278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23458818009755983, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9208404463312233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.6038775223922377, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1537734913477362, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.9456052356263673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5186187551543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3854429882347197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.207768077860256, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.679783151927174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1980420648387218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9172183651864843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6261377737390668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.045292049589975354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2217632720001665, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29981389269252645, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5186187551543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.26334038528520787, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.0130571735899334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.578762187672553, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.483227203567641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34895535083478973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9172183651864843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.045292049589975354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3509041890975233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29683080856981814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0585498718239097, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3535202734209607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.031903275619466376, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9583762620562697, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.578762187672553, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.354894455485343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8724855845452635, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2581866745103873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1980420648387218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4538384730156564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7319051642424063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.023359903402335097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9208404463312233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5423192573214752, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.23641521407793628, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5186187551543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5183972521946126, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.189711446871444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2872432439685959, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.108916067396292, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5448807143606316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5473199523906342, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1980420648387218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9208404463312233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2217632720001665, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.01139162377137587, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2935705539122297, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5186187551543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3854429882347197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3850927850721832, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.207768077860256, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5448807143606316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.679783151927174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1980420648387218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05535986290286765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9208404463312233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2217632720001665, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.01139162377137587, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7565213412112606, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.22782103543066046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3854429882347197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3697960022209252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9045234263203707, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.207768077860256, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.679783151927174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1980420648387218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9172183651864843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7079032644157812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.857757747844734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9208404463312233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3061166083902176, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29683080856981814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.808256685845947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3854429882347197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7342356833266419, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.018963541417965857, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12091004390966464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.578762187672553, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8695769686220256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34895535083478973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9172183651864843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9208404463312233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5350522030255673, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3073203961950336, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.375022066112686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.808256685845947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3854429882347197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.019584083105698147, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0651909971609594, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.578762187672553, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.716645253862953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2387095117773852, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.483227203567641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34895535083478973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9748877773462377, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.045292049589975354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3509041890975233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.083480559057139, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.808256685845947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3535202734209607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.848005123135772, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5452431217330362, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3162501027340038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9184899773638215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34895535083478973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3203530190264454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0914150050104223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8617940748557142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.057843807581113536, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3509041890975233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29683080856981814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.808256685845947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3535202734209607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0375889545020862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.2564570090157354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5708575761004275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.578762187672553, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6558540193164777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.483227203567641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34895535083478973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9172183651864843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.045292049589975354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3509041890975233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29683080856981814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.586542682292954, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.808256685845947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3535202734209607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0821300970226098, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3616145893709546, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.578762187672553, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.639319823763787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5448807143606316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0374953447000994, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9392136738968435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1734011089137053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9457041601942833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.356395656836527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34911935678608974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9208404463312233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2217632720001665, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.01139162377137587, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8347530431014745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3854429882347197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.642530625500499, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0717155307270074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.207768077860256, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6912957757216787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5448807143606316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.679783151927174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4442844698479127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1080270247986395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9208404463312233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.168563822585234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.01139162377137587, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1653493230461924, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8985893478722717, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3854429882347197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3637171585933665, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.207768077860256, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.483227203567641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26439470803675863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1390050182772686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1617209239738107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.045292049589975354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3509041890975233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6435866743485726, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.9807107234527517, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.808256685845947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10301527348224859, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05012413230421431, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.5393996822886855, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5481980583751813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4206177200623449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.178055616157877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1617209239738107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9550092765918157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.045292049589975354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3509041890975233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6435866743485726, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.9807107234527517, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.040090199497594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10301527348224859, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05012413230421431, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5061960881935283, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.5393996822886855, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.941899765175151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.5329975854802487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0032974866271001657, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4192895609084544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1470349061814918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4111669578835373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0424522483600027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.045292049589975354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3509041890975233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5113618356407413, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.430388566638043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5882067517436376, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6830169398317798, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6767180891201185, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8940920412153768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.763256253711116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6215402553297585, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.242836579539806, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.27887738850058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.673852133547909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0010329401194888, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4192895609084544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.541627674507104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4111669578835373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0424522483600027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.045292049589975354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3509041890975233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5113618356407413, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4647837816385882, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4277487540384017, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6830169398317798, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44495966334653425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5034242157014845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9600346215858966, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6215402553297585, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.163668375915458, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7284236026557211, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.483227203567641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26439470803675863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1390050182772686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1617209239738107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28901109681260095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.045292049589975354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3509041890975233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4855829092286833, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.540350626883237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.808256685845947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10301527348224859, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05012413230421431, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.41569827045639385, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.5393996822886855, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2365505013572897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.56357686252537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4601374051828092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9172183651864843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0195343686279714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15024234450942364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2927558102066916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3509041890975233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46458497217815065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7029593120929323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.808256685845947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3535202734209607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8211577532350081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.838862906558155, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.32063122933737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.483227203567641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4601374051828092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9172183651864843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.281672148133168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15024234450942364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2927558102066916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7774499758072528, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5885547070869562, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.808256685845947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3535202734209607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8211577532350081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.838862906558155, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.08754466172796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.051360665557396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4601374051828092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.87585883349702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26004840752217934, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.18500589859259, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.097882741173797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46458497217815065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7412357808527223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.808256685845947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3535202734209607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4126801672706326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06004764768822923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8579467976393129, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.621157953295581, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.483227203567641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4601374051828092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.862905232058569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2143939804919512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15024234450942364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9576287802059357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3509041890975233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33400042511816286, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.070665952957146, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.808256685845947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3535202734209607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8211577532350081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.643848212633862, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.632587478585721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4601374051828092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9172183651864843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7923077906998827, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.436077918770079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15024234450942364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.026232815599557757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2927558102066916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3509041890975233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46458497217815065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.808256685845947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3535202734209607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6313517583634893, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8211577532350081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.838862906558155, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.389483685921123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4601374051828092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9172183651864843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15024234450942364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2927558102066916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3509041890975233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46458497217815065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2520350647687934, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.808256685845947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.761186266612893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4525300831744357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8211577532350081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.838862906558155, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.199109135902547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.483227203567641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4601374051828092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9172183651864843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15024234450942364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2927558102066916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3509041890975233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46458497217815065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.808256685845947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3535202734209607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8211577532350081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6603095869156783, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.838862906558155, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.056129969929393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.903264931222826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02208929505923196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.743721906944667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.80206929273631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22102988021229675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1048736219201092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.784156286699858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29683080856981814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7757949106165438, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5889102837526748, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.32680569892166367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.335917991011347, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.056129969929393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9642429451451116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02208929505923196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0475294673206994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.743721906944667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.80206929273631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22102988021229675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.345284073396116, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.857625936878874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.17736965375142638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.4606677760258173, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7757949106165438, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6351587751057846, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6219241575332715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5204554786030278, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.122468826368753, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7367771996276435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.903264931222826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02208929505923196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3492495899335237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3363398359721645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.80206929273631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22102988021229675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5080551758200337, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1821359456770923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.784156286699858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29683080856981814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7757949106165438, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5889102837526748, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7793015678051868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.335917991011347, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.056129969929393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.903264931222826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03826031944654542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.743721906944667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27891864088493346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22102988021229675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1048736219201092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.784156286699858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29683080856981814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.4413599694296138, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7757949106165438, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5889102837526748, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3129291201696923, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.28814708475389783, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.335917991011347, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.056129969929393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9094534767717561, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.679783151927174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03826031944654542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5098631125371444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.80206929273631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2952002321748538, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2523550864719355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03827742186047711, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.174292213659518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.31551350811236556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.5159235405028975, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10793209192489073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37196722002084615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2607499703957276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8228438536015577, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4919628472591793, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.056129969929393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9094534767717561, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8617946599192003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03826031944654542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.743721906944667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.80206929273631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.127538557532385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06804743762819546, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03827742186047711, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.784156286699858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5633024100069943, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9702695412363669, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5889102837526748, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5922915774109027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.32680569892166367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4743511891604497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4919628472591793, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.056129969929393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9094534767717561, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.505330656572183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03826031944654542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.743721906944667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.80206929273631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.127538557532385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1048736219201092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.258022770661398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3533652233187895, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.842085860783035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5889102837526748, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3129291201696923, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.32680569892166367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7428219664639126, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.8982024237672115, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.056129969929393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.903264931222826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05039326578381624, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.743721906944667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.80206929273631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22102988021229675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3235469880766819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1048736219201092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.784156286699858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.42977072886335976, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.5815524467938995, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5889102837526748, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29086783493684687, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.757806282214595, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.335917991011347, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.058267419118348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5232599805474493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.679783151927174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03826031944654542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.743721906944667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.80206929273631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.127538557532385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.005374938629605919, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09253522080500526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.784156286699858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.31551350811236556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1757308576520316, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1981436606915225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3129291201696923, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0265313647278211, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5340875054559281, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4919628472591793, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.056129969929393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.903264931222826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02208929505923196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9530575962894465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.80206929273631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22102988021229675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1048736219201092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.784156286699858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29683080856981814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5927143324940999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8106823706439568, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.789700878076654, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2512911824146795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.335917991011347, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.056129969929393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9094534767717561, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3320975355948517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03826031944654542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.743721906944667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1946612195022983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.127538557532385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0777115541470735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.784156286699858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.31551350811236556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1033883961354136, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5889102837526748, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3129291201696923, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.32680569892166367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4919628472591793, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.056129969929393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9094534767717561, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0936151663055425, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.039210213298600284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.743721906944667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.80206929273631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.127538557532385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2215893220566298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.784156286699858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0695762658225883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5186187551543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.177508184295678, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.447058668196067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.32680569892166367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4919628472591793, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.405663212357269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.903264931222826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02208929505923196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.743721906944667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9077730143704303, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18751450371988906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1048736219201092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.784156286699858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29683080856981814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.26165721582478707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5889102837526748, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.32680569892166367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.335917991011347, enabled: true}
species:
  - id: 53
    best_fitness: 10
    last_improved: 38
    created: 37
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911]
    representative:
      id: 9803
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.3266513014161587, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8485968085985722, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5590513960248047, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.668527702058913, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.6729838907487724, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6492511665255964, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.5119859093361177, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2940702065646935, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.897703015621631, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2691845716309939, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.4086078198862864, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.10939922479145398, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.3219540434204486, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1646188888288889, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8903049300311672, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.5450189004607355, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.07644819789698798, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5926297049045384, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.14989903168023427, enabled: true}
  - id: 111
    best_fitness: 8.112269525668244
    last_improved: 94
    created: 65
    members: [9912, 9913, 9914, 9915, 9916, 9917, 9918]
    representative:
      id: 9829
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.4465077045526313, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7490710588954886, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1690526493011015, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5841095861327478, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.5447548069694057, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.28144215332355876, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.3346639618285803, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 3.4818390821571072, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4511981461801837, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.17503162947987827, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.2435788290497176, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.273959937372016, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.362641446012204, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.362995062350433, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -5.793938162839848, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 133
    best_fitness: 10
    last_improved: 86
    created: 78
    members: [9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944]
    representative:
      id: 9861
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.3836385121609593, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.38664297176140083, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.5929826411569317, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.1206774283956653, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5862100918883076, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3106767999251099, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5048718835782985, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.0947297666957253, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.0664251808278316, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9860106619671525, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.2170574950422524, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.943358719633815, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9137405014474682, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.449252631602345, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7784591903756282, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.21781003697984613, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.3243870983694401, enabled: true}
  - id: 147
    best_fitness: 10
    last_improved: 86
    created: 84
    members: [9945, 9946, 9947, 9948, 9997, 9998]
    representative:
      id: 9868
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.748119516470073, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.18068227907478127, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.5076577811444016, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7358429761954186, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.8349162636359082, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.3948900776997986, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.8894684402815574, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7928184710451193, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.38891914065559974, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.25166278596001557, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 3.830862655595679, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3663744683571677, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.100446308529529, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.4518041408370645, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.025268614839316, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3883675765795733, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2138204060019236, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9141206370834289, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5321860679450829, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9354694385199718, enabled: true}
  - id: 157
    best_fitness: 10
    last_improved: 94
    created: 94
    members: [9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9967, 9968, 9969, 9970, 9971, 9972, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9983, 9984, 9985, 9986]
    representative:
      id: 9883
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.27887738850058, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.088313850273206, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.710017432248155, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.34895535083478973, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4111669578835373, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.0424522483600027, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.045292049589975354, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6721405297374372, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.29683080856981814, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.4647837816385882, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.808256685845947, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.1832417327659529, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.2575541949574407, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.9600346215858966, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.04222518716377835, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -4.578762187672553, enabled: true}
  - id: 160
    best_fitness: 2.8143021449360415
    last_improved: 98
    created: 98
    members: [9982]
    representative:
      id: 9873
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.27887738850058, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.8588635111576954, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.1427329410943963, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.34895535083478973, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.9172183651864843, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.43536052943011994, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.2197603503066152, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.045292049589975354, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.3509041890975233, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5113618356407413, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6108298273542998, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.808256685845947, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6777870211107668, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.04222518716377835, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -4.578762187672553, enabled: true}
  - id: 161
    best_fitness: 5.806547805165909
    last_improved: 98
    created: 98
    members: [9966, 9973, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9999]
    representative:
      id: 9881
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.056129969929393, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.4235781493537387, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.679783151927174, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.02208929505923196, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.0556864189426802, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.743721906944667, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.06629968494674826, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9208404463312233, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.3509041890975233, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9861878308776668, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.5186187551543, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8639749891841244, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.208908745969872, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.32680569892166367, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -4.335917991011347, enabled: true}
  - id: 162
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9919]
    representative:
      id: 9919
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.5232219957490782, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9460436472762991, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.1955280241624155, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.8688836454161541, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1690526493011015, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.41057816535144376, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.5447548069694057, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.28144215332355876, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.067725797294045, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7551976863963712, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.08185671860536231, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.3114025616466578, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9105991132921742, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.331218797950296, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5889257789423552, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.599026701195267, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.362995062350433, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -5.162438823798783, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.25218867505197906, enabled: true}
champion:
  fitness: 10
  generation: 6
  genome:
    id: 631
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3906024473388059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7195197412703807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0476570220647674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6557559245591342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0249206684429093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47525347326741296, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8005219947092221, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6700080726258731, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1197277625810798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1669774656378089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19038467348724164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11002453765297693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4133916710904802, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1662860359567642, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3925138533319745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20115838063223168, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20073626538422285, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46638655300255344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5741468662017122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6226132323275961, enabled: true}
history:
  - [0, 0.2865833921127156, 0.006350332042128485, 0.03539041786347778, 0, 16, 3, 6, 20, 0]
  - [1, 0.3154927165316759, 0.012885200100962528, 0.05469161136105431, 0, 121, 5, 6, 20, 0]
  - [2, 0.9567924234157552, 0.021917999322451552, 0.1116615915760719, 0, 222, 6, 6, 20.01, 0.01]
  - [3, 2.4297232739330643, 0.14895156759141548, 0.3477311433955727, 0, 362, 6, 6, 20, 0]
  - [4, 6.729166829765473, 0.21680258466441946, 0.7625655700484307, 0, 438, 6, 6, 20, 0]
  - [5, 9.2477107170793, 0.564591417631926, 1.485086651105053, 0, 557, 5, 6, 20, 0]
  - [6, 10, 0.5591920558559648, 1.7341026053779234, 0, 631, 4, 6, 20, 0]
  - [7, 10, 0.4753784416784212, 1.7387727498518568, 0, 700, 3, 6, 20, 0]
  - [8, 10, 0.4313074978561602, 1.5855951786978686, 0, 800, 4, 6, 20, 0]
  - [9, 10, 0.5664273803959734, 1.7931894039022294, 0, 900, 3, 6, 20, 0]
  - [10, 10, 0.5504896189481399, 1.6832344459163853, 0, 1000, 6, 6, 20, 0]
  - [11, 10, 0.7110165452197938, 1.7852337780965508, 0, 1100, 8, 6, 20, 0]
  - [12, 10, 0.7726415318548149, 1.8608051337501306, 0, 1200, 8, 6, 20, 0]
  - [13, 10, 0.9690538559471871, 2.009739377797225, 0, 1300, 6, 6, 20, 0]
  - [14, 10, 0.6375924528778046, 1.7116145358707662, 0, 1400, 8, 6, 20, 0]
  - [15, 10, 0.34427091983685465, 1.3640091496378344, 0, 1500, 6, 6, 20, 0]
  - [16, 10, 0.5967299316204364, 1.6747394894949565, 0, 1616, 4, 6, 20, 0]
  - [17, 10, 0.6688356899081979, 1.8989564529986562, 0, 1794, 4, 6, 20, 0]
  - [18, 10, 0.8312164816418636, 2.1670189422859374, 0, 1822, 3, 6, 20, 0]
  - [19, 10, 0.8960302316670107, 2.108453793249464, 0, 1967, 3, 6, 20, 0]
  - [20, 10, 0.7835115631864304, 1.955628802851469, 0, 2081, 4, 6, 20, 0]
  - [21, 10, 0.6228312055458338, 1.7610509969490782, 0, 2170, 4, 6, 20, 0]
  - [22, 10, 0.7792201745695186, 1.9963627819001442, 0, 2255, 5, 6, 20, 0]
  - [23, 10, 0.969580951361706, 2.081965367548541, 0, 2320, 4, 6, 20, 0]
  - [24, 10, 0.8968684516961516, 2.145730850021713, 0, 2450, 3, 6, 20, 0]
  - [25, 10, 0.9900043221681193, 2.224399803653036, 0, 2557, 4, 6, 20, 0]
  - [26, 10, 0.8839963837461212, 1.928870721211592, 0, 2651, 7, 6, 20, 0]
  - [27, 10, 0.8294062703673059, 1.8093177833761946, 0, 2744, 6, 6, 20, 0]
  - [28, 10, 0.804118429492884, 1.8198377705184692, 0, 2837, 5, 6, 20, 0]
  - [29, 10, 0.6256275766956216, 1.7539071740225352, 0, 2946, 4, 6, 20, 0]
  - [30, 10, 0.8161454483641828, 2.299041658837401, 0, 3013, 10, 6, 20, 0]
  - [31, 10, 1.2158638338034067, 2.4132798595374174, 0, 3100, 10, 6, 20, 0]
  - [32, 10, 0.8455877979836322, 1.9966324045944326, 0, 3223, 6, 6, 20, 0]
  - [33, 10, 0.6710280019666109, 1.5903308244297978, 0, 3300, 4, 6, 20, 0]
  - [34, 10, 1.1025131418158955, 2.026816193950339, 0, 3400, 4, 6, 20, 0]
  - [35, 10, 1.146484808287214, 2.3304565410617184, 0, 3500, 6, 6, 20, 0]
  - [36, 10, 1.0710771437394788, 2.163563943657945, 0, 3600, 7, 6, 20, 0]
  - [37, 10, 0.952511691860745, 1.6967576853009074, 0, 3700, 9, 6, 20, 0]
  - [38, 10, 1.3786415574812745, 2.142663789949252, 0, 3800, 5, 6, 20, 0]
  - [39, 10, 0.842619893396233, 2.0388439503567515, 0, 3964, 10, 6, 20, 0]
  - [40, 10, 1.3219122124616678, 2.523407625820034, 0, 4072, 10, 6, 20, 0]
  - [41, 10, 1.522728790177108, 2.5586413363747926, 0, 4144, 8, 6, 20, 0]
  - [42, 10, 1.5987255922804897, 2.7063858469833617, 0, 4229, 8, 6, 20, 0]
  - [43, 10, 1.5366921282277268, 2.8981146058023395, 0, 4338, 8, 6, 20, 0]
  - [44, 10, 1.8428265709844565, 2.900391152134829, 0, 4400, 9, 6, 20, 0]
  - [45, 10, 1.3931830371591252, 2.6663212616741596, 0, 4500, 8, 6, 20.01, 0.01]
  - [46, 10, 1.1265036557282462, 2.574727271425502, 0, 4600, 10, 6, 20, 0]
  - [47, 10, 1.3381689555832152, 2.839147984194349, 0, 4700, 10, 6, 20, 0]
  - [48, 10, 1.2670265553318252, 2.7929572732733217, 0, 4847, 12, 6, 20, 0]
  - [49, 10, 1.3609500019683165, 2.724709965134913, 0, 4906, 7, 6, 20, 0]
  - [50, 10, 1.8519439247566938, 3.2864260381860513, 0, 5014, 7, 6, 20.01, 0.01]
  - [51, 10, 1.2277641716617353, 2.5978095679052706, 0, 5113, 7, 6, 20, 0]
  - [52, 10, 1.2104164907771897, 2.588648662344739, 0, 5215, 7, 6, 20, 0]
  - [53, 10, 1.5444828932912262, 2.7167876925247105, 0, 5317, 7, 6, 20, 0]
  - [54, 10, 1.9748200178432795, 3.1207631018807, 0, 5408, 7, 6, 20, 0]
  - [55, 10, 1.9694504324454396, 3.249945385118994, 0, 5515, 9, 6, 20, 0]
  - [56, 10, 2.0817668746643623, 3.1717128929039546, 0, 5606, 11, 6, 20, 0]
  - [57, 10, 1.606541246498374, 3.100730275469291, 0, 5711, 10, 6, 20, 0]
  - [58, 10, 1.3170249619155054, 2.820116971129832, 0, 5809, 12, 6, 20, 0]
  - [59, 10, 1.5912820218843464, 3.034795555249543, 0, 5908, 8, 6, 20, 0]
  - [60, 10, 1.4739368251115872, 3.1023831387391287, 0, 6014, 8, 6, 20.01, 0.01]
  - [61, 10, 1.439635882754521, 3.0702913916501346, 0, 6105, 11, 6, 20.01, 0.01]
  - [62, 10, 1.3418533173518963, 2.9026064594151495, 0, 6212, 9, 6, 20, 0]
  - [63, 10, 1.0720463409754992, 2.369765952697295, 0, 6300, 8, 6, 20, 0]
  - [64, 10, 1.1919899682195918, 2.5711516731575053, 0, 6400, 9, 6, 20.01, 0.01]
  - [65, 10, 1.1848313427448467, 2.4946689555655723, 0, 6500, 7, 6, 19.99, 0.04]
  - [66, 10, 1.5076849153083582, 2.6174956467663644, 0, 6600, 9, 6, 20, 0.02]
  - [67, 10, 1.2864532482130304, 2.5367201624128337, 0, 6700, 11, 6, 20, 0]
  - [68, 10, 1.7041903709373754, 2.787677260756982, 0, 6800, 11, 6, 20, 0]
  - [69, 10, 1.442780669410839, 2.7893845653515474, 0, 6900, 12, 6, 20, 0]
  - [70, 10, 1.7300634025613086, 3.118625877961581, 0, 7000, 12, 6, 20, 0]
  - [71, 10, 1.9331147590767888, 3.468020673175389, 0, 7100, 10, 6, 20, 0]
  - [72, 10, 2.376665931944113, 3.4785270313142327, 0, 7200, 10, 6, 20, 0]
  - [73, 10, 1.6115954730446829, 3.0462815304592006, 0, 7300, 7, 6, 20, 0]
  - [74, 10, 1.422866195173589, 2.9128039166432, 0, 7400, 8, 6, 20, 0]
  - [75, 10, 1.9203175372089967, 3.1431810800014706, 0, 7500, 6, 6, 20, 0]
  - [76, 10, 1.8976743525257547, 3.1461843668360894, 0, 7600, 7, 6, 20, 0]
  - [77, 10, 1.9595485318534172, 2.9991714189999974, 0, 7700, 7, 6, 20, 0]
  - [78, 10, 1.7625711545312945, 3.004810888752514, 0, 7800, 11, 6, 20, 0]
  - [79, 10, 1.9783805095093765, 3.265453562041387, 0, 7900, 10, 6, 20, 0]
  - [80, 10, 1.6508865171210922, 3.097139039234363, 0, 8000, 9, 6, 20, 0]
  - [81, 10, 1.9859668520899065, 3.2575176220534985, 0, 8100, 12, 6, 20, 0]
  - [82, 10, 1.5714471443869493, 2.904190931535953, 0, 8200, 10, 6, 20, 0]
  - [83, 10, 1.7756921964669936, 3.1220488187424382, 0, 8300, 10, 6, 20, 0]
  - [84, 10, 1.9308044221827705, 3.3189537028491967, 0, 8400, 10, 6, 20, 0]
  - [85, 10, 1.7488598278179779, 2.975272265658808, 0, 8500, 10, 6, 20, 0]
  - [86, 10, 2.032457795140736, 3.031200859101302, 0, 8600, 8, 6, 20, 0]
  - [87, 10, 1.4001717022394582, 2.8341950374502334, 0, 8700, 9, 6, 20, 0]
  - [88, 10, 1.8685291665938322, 2.920790474831522, 0, 8800, 8, 6, 20.01, 0.01]
  - [89, 10, 1.5842307366094446, 2.89657231945144, 0, 8900, 10, 6, 20, 0]
  - [90, 10, 1.978145986725489, 3.2351394769086945, 0, 9000, 8, 6, 20, 0]
  - [91, 10, 1.739575851744672, 3.075952523135972, 0, 9117, 7, 6, 20, 0]
  - [92, 10, 1.7733299655644128, 3.095097573648691, 0, 9200, 6, 6, 20, 0]
  - [93, 10, 1.6748609098609715, 3.062414377598288, 0, 9300, 6, 6, 20, 0]
  - [94, 10, 2.0916247143029936, 3.09954414553813, 0, 9400, 6, 6, 20, 0]
  - [95, 10, 1.7701120054579915, 3.1376435794991084, 0, 9500, 7, 6, 20, 0]
  - [96, 10, 1.5178985031440564, 2.7470488967239755, 0, 9600, 5, 6, 20, 0]
  - [97, 10, 1.016959208924271, 2.332736212650524, 0, 9700, 6, 6, 20, 0]
  - [98, 10, 1.4586784699113389, 2.658402275737784, 0, 9800, 8, 6, 20, 0]
# checksum fnv1a64 a209759025dc7d81
