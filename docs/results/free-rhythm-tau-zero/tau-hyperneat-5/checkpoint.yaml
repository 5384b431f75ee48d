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

rng: 4051025027431449494 16311323077297685988 13807357882196483207 1849166749148533757 11973033246384275629 2213351207467751481 3425109814094447069 16417615243686877088 15911973825521598893 11514976848361336102 2827637826324853566 7091942723935349847 12038532886904825570 221308041457975433 17321263433385508066 3703628621564205516 8948862340890874254 17936256034439614418 8770191858106783825 5110489302657397649 5481879008834927313 4109965038256406850 11649764443191533617 2405140932350522349 477965996699215644 4050823026026467857 14122399547357351577 14651718926165796537 11955187806050248756 7335789385546127658 3868799373656109545 13139674999152329365 8098289835718826139 576941140940439976 6591536976356565399 4830709610809792269 12485221700129934375 5054770577959269337 6513743316705451887 16504688526951728913 2987522997869733701 6372674504297215463 1193483698752296209 7100563807275594202 1219233135193890414 13477158501721892908 11968038187077861899 16121628971933959438 17311242024434279395 18265066776999636419 6790676819635609195 3274642644776423202 5367355027241717856 3662828863405610006 17480759014025597962 14246405806987795238 11680702380873717221 894899886666754884 7478585763587678234 2205348448325340694 5507686153374199497 2071021595836846762 14451058324073147230 8847443057843791329 18428928397442288342 3403025772927206380 1816484282668209618 1458003279032933362 232464451642366773 4040883723494572908 12225069714852066422 18312308043948317766 9041368665248528186 17069581154769358954 2658822936754493094 17763323450561008751 8250966881384832557 10254933847334465331 3711527106812634281 2435565715690031879 14261654214978652389 8339834916283863403 11648069487487406579 8099550997487901844 13169124706269917947 15622757981654615013 835834666602194368 16467323501862043373 5657575800106726340 8322965321910740933 1073049524333284095 3893077816312544665 7194980265794835469 17737014341176492955 14650706495066678110 15595282905773788761 14513669440257820359 6842042885032434193 16972968261287126474 14542954378391852750 15928459796997198827 439521165478853103 6886729150052204457 1022196548979908962 14338412264824120501 3780059391532847354 13471118029134803373 15556585295942996358 9113946513915532054 1004889926549158457 954896327020695432 14997093360834899042 8244907077267973310 7538023457748334279 12035988727164024639 17788770373863360660 5164519920144158102 4371206012836594407 5866616340509184843 4139046284882587659 4776709833590805450 1486849576938620783 16656657117304237917 2440642970891451118 16880911188509461115 13643736043350600111 534891665611979316 17742939856031975453 160178926817871812 12168523649761781493 7828197012924319536 12075165070286973772 17218643786686426597 11469042114458026801 17090593873154366497 12681092248394664581 8449140861792009523 4335026397392592772 1201341437097330481 3940160027781360914 9512673603013677965 16521536188322063630 16957617607264533658 5660648529619538391 4981959696320549750 4299043558710568386 17614539699133335743 2617535103002960224 5810381578176996455 5734517049974478983 15728473911393075996 3015050671919950572 11306755008596377116 4605596794978308298 5270280819103931703 2865986151197750043 31604636231740800 2514980182795133789 12198479460351718784 12760141889114063454 3781916757109811074 1511282570139712064 10001255245847917889 2639173938680279947 6301664162147162763 1355243496255162254 14593213794569452205 6404232023121723547 6463664298094678906 13916361619195262020 5030619236685693284 15863569756322944086 17877497688349881767 14474282201388655779 11184732549037812653 8736291813153387006 9535976132872063249 2472478473799151455 2747667144988309938 9067332933184987360 15484689523601369291 17815788255646311647 14316428879878789010 15985674834505187122 11450029250315132678 16846924174533571495 9577570433743167520 12380624552577765481 12186979288275703910 14077045737212228931 5084985777889427216 5724098180222294602 8917942286777062270 5708042974670943733 18273326919385423580 10632657410768108795 2604278877462084654 13189268647346902036 17744485969078454331 16965688706505937632 7051345668855236771 16372875517802838890 7928722396154534135 18012002672601650949 6324383475474174941 11921409018055593342 2026485875193391340 12538641128681950177 10265027309475006949 12967124446460852928 8040282218783316505 15398872033433146945 15799634421275267619 23358025359472520 6387406222298236119 14798209276878155882 4647395911694281538 8294296840527218622 2864581824586186355 11997686885114909352 2326221599179075861 18401677152009142071 14488205626264068789 12838913321460226787 15016104424720121870 18169509886787666933 13668391939665842183 13315504296290579531 13742667329024601207 14307648715761166090 2866674751325518265 13248448249341405537 18288166101589265213 8402698199004853026 15224298944377784704 2584559836015145093 7054024400605523961 5628821878677829501 1844187142345232050 14809702251772506203 12845910099367751039 11271390394005085633 17697281829809428119 15529686815064920192 13223991300520542986 8929113094103976149 18386942015828487612 10173957049003933565 2481668394712005773 3054363345539351252 12200787200607119061 10483976091046221388 16388027790727888165 1173379346739168045 5767751050623699222 17075318223133939534 1088808707353463859 4373436080779837559 9520163922218168694 11798267261828941723 7295604872151995271 13329962696189253887 8112470959885500991 8208854262732725175 18239538078262912199 2642697595343819518 6499957112929981272 14532557374640979237 1387460518576074928 454672033284899378 15981673717631906034 10218333346964818802 10468087834738069333 9898068672564419147 8644540003077401511 12261017814539617455 14365999518323543411 15361629760504102355 17701816580281361973 7962751502105159664 2098723428492798443 9293561839168171996 13721928809278927539 5600112721640130968 7481777106707053157 9119255976777862017 5035775716819634302 833156238806165005 169328302577685383 2260489819969167241 4529379404391958451 8673633480421364487 9063122254789150405 13608735321429088201 1186101447043116428 5519989810891803424 16362443230623333623 17090710010642427192 14951952018878765747 14485937995150974403 445173046356908010 11632521407674058491 3154704752958461912 9926666909517536867 12376068533359047561 10101781795324519274 14512535270832303993 16835995541407275137 10814932282406496333 14398364689237174840 11990424102155352442 9139350878077506256 257
next_genome_id: 10100
next_species_id: 139
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [2, 11, 24], [2, 13, 28], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [9, 8, 21], [10, 7, 23], [11, 8, 25], [12, 6, 27], [13, 5, 29]]
  splits: [[2, 5, 13], [2, 7, 10], [2, 8, 11], [3, 6, 12], [4, 8, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3109489728822732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4203627275872304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9667511996622626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1081874776616143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3657545010240821, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4341565989690663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4710720863002454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7399588245006093, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24792813890353083, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9164966764613551, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09019034509428528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3097112606270034, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4783620637912551, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5661391365567603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2452962826238716, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3109489728822732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4203627275872304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9667511996622626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.348181404615509, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7023921470373995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6943165551671184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9142121257783966, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4710720863002454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24411100149810852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19207898408895727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.702285772440597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13580462542150468, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3097112606270034, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.316393202217439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5874345116204636, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2452962826238716, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3109489728822732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4203627275872304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9667511996622626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1081874776616143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3657545010240821, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4341565989690663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4710720863002454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.45351514636582085, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24792813890353083, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2298017572114417, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.014874733387718872, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6285164806561854, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4783620637912551, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6942819269685441, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0963034109614227, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8842449040366276, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7841245542718642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.008465834589807292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11510872818079629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.348181404615509, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7023921470373995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6700311733253606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4341565989690663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4710720863002454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24411100149810852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.28362497144439686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9429655963246653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8705442064364224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09019034509428528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5883466297991191, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.138431295471212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5661391365567603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0463211275625364, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0965916616912472, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7841245542718642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9667511996622626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03468402120465738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9723028881100476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6817754717265234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.388064391479929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9970987751866174, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6458951712006362, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9619367707742018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19207898408895727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9429655963246653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1168280550702674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2454108738497152, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5918459857936271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.138431295471212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5661391365567603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2626478986627303, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3109489728822732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7841245542718642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26344440285594384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26188288464570203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.348181404615509, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8880064948261461, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7023921470373995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7127142306902865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1384283299418085, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4710720863002454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.20704497142061795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3503298773629586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5525214622037429, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0616572706991363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0915085202486644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34666809082397687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3416387796280667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5661391365567603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.233546069757919, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3109489728822732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7841245542718642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04163189968618486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.348181404615509, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7023921470373995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7127142306902865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4341565989690663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6458951712006362, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24411100149810852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0098881360469278, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9429655963246653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0616572706991363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09019034509428528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0682362157206522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.196726675990723, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5661391365567603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0463211275625364, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15442822417365498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4203627275872304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.424356729063789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1081874776616143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.120699148525029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4341565989690663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4710720863002454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7399588245006093, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5529599203125284, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4152565723746125, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9164966764613551, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09019034509428528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3097112606270034, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2982021037142006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5705430569181393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2452962826238716, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3109489728822732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.035949111788631, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8376456860455508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.348181404615509, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7023921470373995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8526099206154247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4341565989690663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.336462799013379, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.20704497142061795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1820287418672226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9429655963246653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0616572706991363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0915085202486644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7003411851143275, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7061409334080087, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3015046817656951, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.466122526059105, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3109489728822732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4203627275872304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9667511996622626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6346734825247706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4069593504660574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4119306104205107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.056863426970436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6458951712006362, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7399588245006093, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19207898408895727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.005238590501785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09019034509428528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8090948034422571, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.138431295471212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5661391365567603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1333491226078753, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0974611142439237, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7841245542718642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2694707660797349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.348181404615509, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7023921470373995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7127142306902865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4341565989690663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09202416023319832, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4129931830281402, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0098881360469278, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9429655963246653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0616572706991363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.36062475156066176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516858899907998, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3416387796280667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.881593525757738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0463211275625364, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4530169425609853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5781349584580078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.01561150659415389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4597036640914274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7023921470373995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6814641106099678, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4341565989690663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4710720863002454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6695998203698945, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.23756818485429876, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.33949048698271755, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0616572706991363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0915085202486644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6202348086130689, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3416387796280667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2407550480528987, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.889891159519394, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17064597571999385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.002136450559299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4203627275872304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04163189968618486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20296597424624885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.071874361923458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7023921470373995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34173654043328816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4341565989690663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4710720863002454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.20704497142061795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0098881360469278, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9429655963246653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9164966764613551, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0071891687660601, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48312467347138255, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4783620637912551, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2828260059664665, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0463211275625364, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4673706098460019, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7841245542718642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9667511996622626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9987055653219119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7023921470373995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.056863426970436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6458951712006362, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24411100149810852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.804920035226754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9429655963246653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0616572706991363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09019034509428528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5918459857936271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.138431295471212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5661391365567603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6335919479409065, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6586078008803573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16637385985745232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8004820054545363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.858166617581238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3709288425147492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.548575072624518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0371671527978386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8465576766315404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0696429467452286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.373985269996695, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3540791375912733, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6733309279906194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.145097417329529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4028849065749425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9891575707980942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.709435210808073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1202675175502115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7755395859758634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6878550126071215, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6586078008803573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16637385985745232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.974479662167287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.630648507044984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12204808592792338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.548575072624518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.9688395815893243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8465576766315404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10010869091390817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.581013360231089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3540791375912733, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6733309279906194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.145097417329529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7615545891484916, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9891575707980942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3130957196884212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.721948551855255, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9989551697864869, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7755395859758634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8247243367457324, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6586078008803573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16637385985745232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8004820054545363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.858166617581238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8926483029556224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.548575072624518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0371671527978386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8465576766315404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0696429467452286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.373985269996695, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3540791375912733, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6733309279906194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.145097417329529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4028849065749425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9891575707980942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.709435210808073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1202675175502115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7755395859758634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.370160778581437, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6586078008803573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16637385985745232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8004820054545363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.304346097754431, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7315283569077262, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.548575072624518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.278842613188459, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8465576766315404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0696429467452286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.686964958121176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3540791375912733, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6733309279906194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.145097417329529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.035726017855999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.668186243901008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.323115798686544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3880794701408044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7755395859758634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.091187691055496, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6586078008803573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16637385985745232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8004820054545363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.858166617581238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12204808592792338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4879537081771242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1020972143129324, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8465576766315404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0696429467452286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.686964958121176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3540791375912733, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5471414778943531, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3643591595600334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.4316886053946245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9891575707980942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.323115798686544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3880794701408044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7755395859758634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.346918096292942, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6586078008803573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16637385985745232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.869549810148146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.858166617581238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12204808592792338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.548575072624518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.517098134033087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8465576766315404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0696429467452286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.650450857684396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3540791375912733, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6733309279906194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.145097417329529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4028849065749425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9891575707980942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.323115798686544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.753818606161723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1202675175502115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.643865707427439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6878550126071215, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.190136461521765, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16637385985745232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8004820054545363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.032589025207683, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12204808592792338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2906620267499603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5928546420453733, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8465576766315404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.945464454168262, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.373985269996695, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3540791375912733, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13918014070535856, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.145097417329529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.942590785064429, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2300452612365761, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2860732676876445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3880794701408044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7755395859758634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.628195277518962, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6586078008803573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16637385985745232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8004820054545363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.858166617581238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3709288425147492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2906620267499603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.517098134033087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8465576766315404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0696429467452286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.373985269996695, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3540791375912733, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6733309279906194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05365415411297571, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9695700014159354, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9891575707980942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.709435210808073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.064873538242284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3880794701408044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7755395859758634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.296522310819523, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21374623916023427, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02692618907998348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8004820054545363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6004043434802302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9916935604272734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6808234303001717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0371671527978386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.7210391424376184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9348665841991514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23962159252827941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5637415441310865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8522877688652362, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.145097417329529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0024769750103593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9891575707980942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.709435210808073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3880794701408044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.423985150787647, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3932426405468257, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20222240976696004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.791465150754852, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8575017653737554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5265951236855844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0703969099485622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30339488097224704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6151933554923974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4462490134748496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6642867225298594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7820517565559518, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4710720863002454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7399588245006093, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19913770972816958, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9948960028445804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23991733686989797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5930370659939137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8104430264593399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5330408200904019, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2724972051295467, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20222240976696004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.34965483971626937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0798340071173496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8867430727107877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4424695937062847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23625168443992797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6151933554923974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4462490134748496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9925015072990795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36368340452368253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14530191085469174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7399588245006093, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8576275418177097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.351252852792112, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08768609434305913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2105712628256806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.749987496150111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.173521201496191, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8261139402510269, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3296992679774615, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20222240976696004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.791465150754852, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8575017653737554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.1586898533956544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5751550604231106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30339488097224704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6151933554923974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4462490134748496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8946044262294248, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7275709148666101, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4710720863002454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4521562139266609, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19913770972816958, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9948960028445804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23991733686989797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5930370659939137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8104430264593399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5330408200904019, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2724972051295467, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06881301677223378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.34965483971626937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8575017653737554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.010672533556098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0703969099485622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23625168443992797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08877845736747458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4462490134748496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6642867225298594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36368340452368253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8541564134022442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1310140477430063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19913770972816958, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.351252852792112, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23991733686989797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5930370659939137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5157892514679816, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5330408200904019, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4100396919645497, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20222240976696004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.791465150754852, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.662658478598912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5265951236855844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7615936692925268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30339488097224704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6151933554923974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4462490134748496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6642867225298594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7820517565559518, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4710720863002454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7480238384766573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19913770972816958, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9948960028445804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10085400915633488, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5930370659939137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8104430264593399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5544384501158197, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2724972051295467, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20222240976696004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.34965483971626937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8575017653737554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1671740225709826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0703969099485622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30339488097224704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7377254229908914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4462490134748496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6642867225298594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3278975804129576, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4710720863002454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7399588245006093, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8015231873420926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9948960028445804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23991733686989797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5930370659939137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6718628741441834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5330408200904019, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2724972051295467, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20222240976696004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03730263999140865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6768082741002335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5265951236855844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0703969099485622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10849551472016572, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8310188351708608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4462490134748496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6642867225298594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8258517309487485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4710720863002454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7399588245006093, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19913770972816958, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4752519233003474, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23991733686989797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5930370659939137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8104430264593399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0111137732020785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2724972051295467, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0853071916817984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44226851079954843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0117294127114826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5841858476262733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1774403153041522, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37926222208419863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.671108932249739, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8465576766315404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8314311052022136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4216752615862354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2863607712788143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48364517794842055, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7884483723777034, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3364813486043636, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9891575707980942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5453366551222585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.80573457397236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41657330970150463, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.386069100526404, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0853071916817984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44226851079954843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0117294127114826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5841858476262733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1774403153041522, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37926222208419863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6256136646413344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8465576766315404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8314311052022136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4216752615862354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.858704993951013, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48364517794842055, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7884483723777034, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.368706443177007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9891575707980942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6678235101900598, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.80573457397236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41657330970150463, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.386069100526404, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0853071916817984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44226851079954843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0117294127114826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06283004722358643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.574901394475504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37926222208419863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.671108932249739, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8465576766315404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5917185160459164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4216752615862354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17349062282850858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48364517794842055, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5942898484821241, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.657022933191377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9891575707980942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3032116027124916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.254384391857688, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.733262792491066, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7892374506629056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.882747681701151, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0853071916817984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44226851079954843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1408410872818524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16095723090020037, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1774403153041522, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37926222208419863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.671108932249739, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8465576766315404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.878740433128095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4216752615862354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2863607712788143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15474790036596137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7884483723777034, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3364813486043636, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9891575707980942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5453366551222585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.80573457397236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.15659965530036246, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.386069100526404, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4536766170119995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44226851079954843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0117294127114826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5841858476262733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1774403153041522, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37926222208419863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.671108932249739, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.6227741878011894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5917185160459164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4216752615862354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27238085586150707, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5882587709800963, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6284594227025291, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3364813486043636, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9891575707980942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4905692239669472, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.254384391857688, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.80573457397236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3171796654763315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.386069100526404, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5485548365139177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44226851079954843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0117294127114826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5841858476262733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1774403153041522, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37926222208419863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.747359197349518, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8465576766315404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8314311052022136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4216752615862354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08653586158686244, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48364517794842055, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7884483723777034, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3364813486043636, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9891575707980942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5453366551222585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.80573457397236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41657330970150463, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.386069100526404, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7037681920614005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10109973651990414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4086486061675549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.310624238285705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2614501794347899, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7132836116895995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.482378166317043, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7007847177578265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4264558318055899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4784261897292713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.28731416696133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0388244312216686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.216333817986345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8122157216547087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3362692903143825, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.319374128282318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1202675175502115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1275139850043039, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1490059464428697, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7037681920614005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7817680125940077, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4086486061675549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.106083069301809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5601784916315308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47616035026482734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7132836116895995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.146176559351069, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7007847177578265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3864296033192216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22206933309938603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.28731416696133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26341538497737504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.216333817986345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9767596728020428, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3362692903143825, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.319374128282318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1202675175502115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7314221421966558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1490059464428697, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7037681920614005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17865260181024387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7630727490733951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.485701195130704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2614501794347899, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37631728403103365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7132836116895995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.688710989603407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7007847177578265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4264558318055899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4784261897292713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.28731416696133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0388244312216686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.26048206614694, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8122157216547087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3362692903143825, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.319374128282318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1202675175502115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9098573298087529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1490059464428697, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.20235933458073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4199585453682595, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3878192275056767, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.106083069301809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5793709964482786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18940361642542036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.207460582537295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7007847177578265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4264558318055899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3324812662084873, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.28731416696133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0388244312216686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8599640963618689, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8122157216547087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3362692903143825, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.1042914690607715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1202675175502115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1409189064817573, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1490059464428697, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3844568934542207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10109973651990414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4086486061675549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.106083069301809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2614501794347899, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18940361642542036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.391422792985237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7007847177578265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4264558318055899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4784261897292713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.233661345965746, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0388244312216686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.216333817986345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8122157216547087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3362692903143825, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.012370339265246, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5063202553860036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7314221421966558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1490059464428697, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.20235933458073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10109973651990414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4086486061675549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.106083069301809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2781769503818121, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11392131541854134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.104401156467356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3909948031806387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4264558318055899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22206933309938603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.28731416696133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05838832130093996, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.216333817986345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8122157216547087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40151335304375024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.1106860508744507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1202675175502115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7314221421966558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1490059464428697, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.20235933458073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10109973651990414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.951879723700894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.106083069301809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2614501794347899, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7989346562359544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7990238453446156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.6898111418402735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7007847177578265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4264558318055899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4784261897292713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.28731416696133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0388244312216686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.732202768711819, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8770235276940322, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.35185590197369576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.308161949857397, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1202675175502115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1275139850043039, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1490059464428697, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.20235933458073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10109973651990414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4086486061675549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0519191620537689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5793709964482786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18940361642542036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.391422792985237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7007847177578265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4264558318055899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.34479998322251326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.195915178516235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0388244312216686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.216333817986345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5205391059131155, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3362692903143825, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.319374128282318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9771012728081616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7314221421966558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3062774066834706, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8568411924473676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5192793534948812, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1760307328461415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.171405088215116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7171255035961855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6071769964657039, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.522428427213853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.1293505753942386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2326910855973963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5056079243565985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1067053888614933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8310968190857502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3675122921259706, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2187402543785084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4788068716884145, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14531008133373646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6131382752793741, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2626927214181425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2937724564382226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0216964999294942, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.092321719625023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5595183884958901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1760307328461415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.3751656575612285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7171255035961855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6071769964657039, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.522428427213853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.1293505753942386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2326910855973963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5056079243565985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1067053888614933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4991772596422273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3675122921259706, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2187402543785084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8255171093443381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6693339594766645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6131382752793741, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2626927214181425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2937724564382226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0771030276677245, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8568411924473676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3252821249519273, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6020157663118495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.689529333943316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7171255035961855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5750154472947588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.522428427213853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.1293505753942386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2326910855973963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5056079243565985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8656758199928254, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8310968190857502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3675122921259706, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4220193997279449, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.005511532240564443, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14531008133373646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6131382752793741, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3950378359128872, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2937724564382226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0216964999294942, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8568411924473676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9640576872041677, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1760307328461415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.636189591713364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7171255035961855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9844534455809885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.522428427213853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.1293505753942386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2326910855973963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5056079243565985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1067053888614933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8310968190857502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5699196917674634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2187402543785084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8255171093443381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6693339594766645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5624171230426667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0866409163699924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05747323274251287, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0771030276677245, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8568411924473676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5192793534948812, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06981962146464649, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.636189591713364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7171255035961855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6071769964657039, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.522428427213853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.1293505753942386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8707724299042863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26968556618265344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1067053888614933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8310968190857502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7280659652837808, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2187402543785084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4788068716884145, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03968464836225338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5624171230426667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0866409163699924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05747323274251287, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0216964999294942, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.566780331520007, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5595183884958901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1760307328461415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.171405088215116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8419147775285866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2288643104695318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9667202081993027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.1293505753942386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1473215526455607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43322211868957317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1067053888614933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8310968190857502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5737668998280945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2187402543785084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8255171093443381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6693339594766645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6131382752793741, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2759876343436374, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2937724564382226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0216964999294942, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5240970656389834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5192793534948812, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1760307328461415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.485411617689834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7171255035961855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6071769964657039, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.522428427213853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.1293505753942386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1136586063056773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5056079243565985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1067053888614933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8310968190857502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3675122921259706, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2187402543785084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4788068716884145, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14531008133373646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6131382752793741, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6707632191086463, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2937724564382226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3390077403905685, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8568411924473676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5003101343881109, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1760307328461415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.649701427775551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7960840460153429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6071769964657039, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.522428427213853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.1293505753942386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2326910855973963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5056079243565985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1067053888614933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8310968190857502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.36878280479363895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2187402543785084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4788068716884145, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14531008133373646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6131382752793741, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2626927214181425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2937724564382226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0216964999294942, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6550106754241227, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5595183884958901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1760307328461415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.069245492578219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7171255035961855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2288643104695318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.522428427213853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.1293505753942386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2326910855973963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30640619077940906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1067053888614933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8310968190857502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21246244334115005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2187402543785084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8255171093443381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6693339594766645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5624171230426667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2433979461389963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6397994091047001, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0771030276677245, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.45153342068477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5595183884958901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4186631184354539, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.241210507552575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7591332557019749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2288643104695318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.522428427213853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.1293505753942386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2326910855973963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5056079243565985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1067053888614933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8310968190857502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20213295978172324, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.025629229981122, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8255171093443381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6693339594766645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8994085711794308, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0866409163699924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44806552163963725, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0771030276677245, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6828832180193516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01940507219734605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6089562746064612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.370064913266978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7860459053318074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5598823640797156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8617883723607984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5188243979462885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47454049661766196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4590186470437414, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.050931909250886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3259365668783065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6043919638251831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.502653829688296, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8138649566350797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7891593633814973, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.650322678410461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8949416425027326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.09031523844697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4720326807473751, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6828832180193516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01940507219734605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6089562746064612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.370064913266978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7860459053318074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5598849912232291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8617883723607984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5188243979462885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29233440388349347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4605798875133695, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.050931909250886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3259365668783065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6043919638251831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.502653829688296, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2446504255287113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6317476471578382, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.650322678410461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8949416425027326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5312582248060536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4246364018176625, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6828832180193516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01940507219734605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6089562746064612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.370064913266978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7860459053318074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6368155073075469, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.465957238256668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5188243979462885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29233440388349347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9393018794236836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.389822901797133, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3259365668783065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2686356260338374, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.502653829688296, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.068402259368745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6317476471578382, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.650322678410461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3362040589647761, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.09031523844697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4246364018176625, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6828832180193516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01940507219734605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6089562746064612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.181268078742141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7860459053318074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4085472253784724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8617883723607984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5188243979462885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29233440388349347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.393863485185347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.050931909250886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3259365668783065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6043919638251831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9969021252971162, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39747268987226997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6317476471578382, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.650322678410461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8949416425027326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.09031523844697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6919524086299045, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6828832180193516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2742722309571216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.090210291671794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.370064913266978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7860459053318074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6368155073075469, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6981558437547215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5188243979462885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7264677207999743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.442251849216317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.050931909250886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3259365668783065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6043919638251831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.797072607786821, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8904073209701151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6317476471578382, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.650322678410461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1236655924895524, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.09031523844697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4246364018176625, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.28678637717809, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0923765987789078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.610298527748592, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.370064913266978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5369240277315623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6368155073075469, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8617883723607984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5188243979462885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29233440388349347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9393018794236836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.050931909250886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3259365668783065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1263545687941754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.502653829688296, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39747268987226997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8262266934245711, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5228567303274796, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8949416425027326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0447743974926176, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4246364018176625, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6828832180193516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01940507219734605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6089562746064612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0350320334626213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7860459053318074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2124597490063231, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8617883723607984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5188243979462885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4828345284718216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9174064685806695, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.050931909250886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.99240913398939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1943128948600195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.502653829688296, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39747268987226997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6317476471578382, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.655018418847144, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3093853922841362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.975159584128926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4246364018176625, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4634365091993358, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01940507219734605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6089562746064612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.370064913266978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9636585694623931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6368155073075469, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8617883723607984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5188243979462885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5995208351311345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.426423741245081, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.050931909250886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3259365668783065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.11381683773523, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.502653829688296, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6729686592625064, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.010538912717912519, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.650322678410461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8949416425027326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.09031523844697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4246364018176625, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6828832180193516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01940507219734605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6089562746064612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4042081048290798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3199707496067252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.230010422870299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8617883723607984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5188243979462885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13322423018034688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2089208043086743, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.050931909250886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15795093089706125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05152557455450568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.502653829688296, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.49764585328448663, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6317476471578382, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.650322678410461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8949416425027326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.09031523844697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4246364018176625, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6828832180193516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01940507219734605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6089562746064612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.370064913266978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7860459053318074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6368155073075469, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8617883723607984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2284660594365866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.635721259921997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.153020765911849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.050931909250886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3259365668783065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6043919638251831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7656502458400176, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1902562830244603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.808199324372475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.650322678410461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8949416425027326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.09031523844697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6363839822021125, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6828832180193516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30512273287571634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5086813048848888, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8432871528057135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02575626419544963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6368155073075469, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1390847073223496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.795943138577363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29233440388349347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9393018794236836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.050931909250886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9381075235070835, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6043919638251831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6890107850087808, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39747268987226997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6317476471578382, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.387416937699205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8949416425027326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.09031523844697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.337609738810291, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24538561272387838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3399820851201854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7641377072413394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3130856485885327, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1701413426850639, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2424158125129443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3306368121963471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1180352957415285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9608368046258717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.6533038261892945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5654849244816502, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6860234594221282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3640323258411402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.094458881828691, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7559131958688198, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.025830083185512165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1202675175502115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07953647655313434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9460059347791714, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.00495889192138943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3399820851201854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7680867005912898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3130856485885327, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17460277543298622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2424158125129443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3306368121963471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1180352957415285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.532239786525284, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.0493597258353575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19241027027503954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2679931962221413, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9502578153616954, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.094458881828691, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7012451957472053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45536206122576117, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.5925157102535206, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18853055269603958, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07953647655313434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9460059347791714, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5601996685810093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3268864836740104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2932995656374964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3130856485885327, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1701413426850639, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2424158125129443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4267187193775346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1180352957415285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9608368046258717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.6533038261892945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5654849244816502, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6860234594221282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6918965616109032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.094458881828691, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5860188009799824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.025830083185512165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6973474732022389, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07953647655313434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9460059347791714, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45691512124289546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3399820851201854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38972400335275126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.179915300889978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1701413426850639, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2424158125129443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3306368121963471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.936401235923984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9608368046258717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.0493597258353575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5654849244816502, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9659903764702693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.961658091780415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.094458881828691, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7012451957472053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.025830083185512165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.5925157102535206, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1202675175502115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.584515463468569, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9460059347791714, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6384788052352242, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13429768733302877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9455006954178335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.9921753477072826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3709288425147492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.006572124779963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7913303629762265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.874313998397298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2835810410418824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5211926922178143, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05258863203916697, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3836293069109536, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10491614558451734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1597079939631603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2181818233283845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0721596943057206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.732812010200937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9646664216996907, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0377932092616216, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2509521752607631, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.044833726214911, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13429768733302877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6398928695522201, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.53939488536972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3709288425147492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.006572124779963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7913303629762265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.89628858579065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2835810410418824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9091205083365606, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6899344047997028, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3836293069109536, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1416591683165884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1597079939631603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2181818233283845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0721596943057206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.74092501139016, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5551024851286627, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0377932092616216, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7819631460085337, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.044833726214911, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5546993442624786, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6398928695522201, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.53939488536972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3709288425147492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.006572124779963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7913303629762265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4234365676292455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0733228887840554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.836475731592839, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6899344047997028, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1285403217530059, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6604681530208565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1597079939631603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06448650757212504, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0721596943057206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.732812010200937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5628647091628547, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0377932092616216, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9106675840188507, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.044833726214911, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13429768733302877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6398928695522201, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.372766163071419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3709288425147492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.006572124779963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0159560625501312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.685922081713736, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2835810410418824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9091205083365606, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8922327799912324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3836293069109536, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6604681530208565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7466589974296927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2181818233283845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.13161464528487343, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.732812010200937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5628647091628547, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0377932092616216, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20345364929465448, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.053842823354646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16948125801673108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.724493155074795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05561994948593618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.175116842914126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.548575072624518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.953666325709124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.037317141258915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0835242016065614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.053567080618588, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0089021092261896, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12541351755325186, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38441881529000616, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.349703790627313, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9891575707980942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07789481671956344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8337189433351744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1202675175502115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2491297092354408, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2802753920861947, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08055857735804284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16948125801673108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1909553931636037, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06432219534329292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.175116842914126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.548575072624518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208953397984095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.43425609103775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0835242016065614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6416954994877275, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0089021092261896, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12541351755325186, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9719936204794748, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8108453582487665, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9891575707980942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.35690072192833244, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8337189433351744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27657321225554754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.826689191403936, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2802753920861947, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6273746360978711, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5508164674538955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1909553931636037, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35753685340053476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.167970247182183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3065103253393938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208953397984095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.924131259802941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5378654985551568, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6416954994877275, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3583534354875324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12541351755325186, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6218247480678318, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.678015486385937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.661011716774683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1633606339840583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3658032127161207, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1686595885846925, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2491297092354408, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5206474005055846, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5700406700913161, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6903800880670989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6303665299101073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0872200422397838, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.167970247182183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.017886965558441936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9523697822805686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.6676719081597664, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0835242016065614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.382409153191028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3279400517021729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17493557916753288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.01752301837742931, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.530969318672418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6191766657381381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5803381662339844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1298652206769768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.32206025341253497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3862779962300562, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2802753920861947, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6586078008803573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16637385985745232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2692299646701035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.858166617581238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12204808592792338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07907154356029861, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.517098134033087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9797388950972654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0696429467452286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.88435194454924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3540791375912733, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6733309279906194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.145097417329529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9695700014159354, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9891575707980942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.890973566792625, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.1854189655651677, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3880794701408044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9268678504581995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.06087931449661, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6586078008803573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19949751258909731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.129844583215549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8175388538167128, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8499277362871851, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9876408220868631, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.636334750870424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9797388950972654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0696429467452286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.981468833383429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3540791375912733, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6733309279906194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.145097417329529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9695700014159354, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9891575707980942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08117073222047441, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.1854189655651677, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7342205255867015, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6732925704026926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1039727066903953, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.244737851134166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19949751258909731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.129844583215549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.930510285862047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.105042629420905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9876408220868631, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.440095592431242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.9159679300824726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1169845708215291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.417725379739752, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.594068625427867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9108823230784909, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10950568437564073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0485869982871732, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.677287106337176, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.263148705396121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8947064712538604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7338581770592912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.381056163404501, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3122491840220194, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5426774147704179, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19949751258909731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2692299646701035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.426372392900937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12204808592792338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9876408220868631, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4346582662071663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.121579039969921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3694446217070273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.88435194454924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3540791375912733, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9108823230784909, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11252224456642645, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0900018134603235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.578935927786396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5418488318826575, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.1854189655651677, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7338581770592912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.381056163404501, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.836031575343667, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.244737851134166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19949751258909731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.129844583215549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.61861362861819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8499277362871851, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49948813974021017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.636334750870424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.121579039969921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.695607283367928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.421504225122391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1834514785967272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9108823230784909, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11252224456642645, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0900018134603235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.578935927786396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08117073222047441, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8947064712538604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7338581770592912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.513574499710229, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.089390433069441, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.244737851134166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19949751258909731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8903570151381714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.811667239608512, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8499277362871851, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9876408220868631, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.575229741704039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.121579039969921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9074161613760474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.11861686760394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1834514785967272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9108823230784909, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.516081993214941, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5100584299455524, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.492133962575219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.263148705396121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0695767790035866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7338581770592912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.381056163404501, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1039727066903953, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9268166761144252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16637385985745232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2550851962654996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.858166617581238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7415602521509289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9876408220868631, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.517098134033087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9797388950972654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0696429467452286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.557752856049078, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4581009858179328, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6542647574293688, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11252224456642645, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8646208530185233, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9891575707980942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08117073222047441, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.1854189655651677, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3880794701408044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.051449616217956, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.06087931449661, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1308450935187948, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6557975505148679, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6883932625189333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.317666872846973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11595235372031233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.548575072624518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.517098134033087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3101010973672245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04578271008910395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.45097175891061, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8996232548685357, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.357931208478128, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.145097417329529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4028849065749425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7215728061766697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.709435210808073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3880794701408044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7953064925157434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.179157917173177, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6586078008803573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7287019094789717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6883932625189333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.858166617581238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11595235372031233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.548575072624518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5515113118392707, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3101010973672245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7256191302074659, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.88435194454924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8996232548685357, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6733309279906194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38437678158741506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4028849065749425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9182461565987734, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7759039509322867, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.332240818839933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7766580055705203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7755395859758634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.179157917173177, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2041953933762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7287019094789717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.082445897016338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.858166617581238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11595235372031233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.548575072624518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.517098134033087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3101010973672245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0546634179796854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.315382776805916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3169824058851713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6733309279906194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.145097417329529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4028849065749425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7215728061766697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.709435210808073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3880794701408044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7755395859758634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.179157917173177, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6586078008803573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0736131779290732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6883932625189333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.858166617581238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3680152889494886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.548575072624518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.517098134033087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3101010973672245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7256191302074659, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.88435194454924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8996232548685357, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4927626612564008, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.145097417329529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0140349773888104, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7215728061766697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.709435210808073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3880794701408044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.391094830295705, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.179157917173177, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.102419518692907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7287019094789717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6883932625189333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.858166617581238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11595235372031233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.548575072624518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.004859836740252366, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.5796046436147337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.927563029520689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.88435194454924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8996232548685357, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6733309279906194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.145097417329529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4028849065749425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7215728061766697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8088408915770667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3880794701408044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3730492104516956, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.179157917173177, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6586078008803573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7287019094789717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6883932625189333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.858166617581238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11595235372031233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.548575072624518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.517098134033087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5304237006736163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7256191302074659, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.88435194454924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5071936681455593, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6733309279906194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.145097417329529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4028849065749425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7215728061766697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.709435210808073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05064696389791706, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7755395859758634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.179157917173177, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6586078008803573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7287019094789717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6883932625189333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8872334494833716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1900258343328737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.548575072624518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.517098134033087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3101010973672245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6980119003617758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.88435194454924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8996232548685357, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6733309279906194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.145097417329529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4028849065749425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.968298253768848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.709435210808073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.100217203132261, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3880794701408044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7755395859758634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.179157917173177, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6586078008803573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7287019094789717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2827030287193333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.079201385090307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11595235372031233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.548575072624518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.517098134033087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3101010973672245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7256191302074659, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.88435194454924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8996232548685357, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6733309279906194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.145097417329529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.407436124900375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7215728061766697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.709435210808073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3880794701408044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7755395859758634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.179157917173177, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6586078008803573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7287019094789717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6883932625189333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.858166617581238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46143702739862935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.030780013634509, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.517098134033087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.351050473853406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3432337269654386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.88435194454924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8996232548685357, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.45819701821680026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7226304619843272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.383647776936823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7215728061766697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.709435210808073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7820881911285804, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7755395859758634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.628570983197384, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6586078008803573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7287019094789717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6883932625189333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.858166617581238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11595235372031233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.548575072624518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.517098134033087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3101010973672245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7256191302074659, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.88435194454924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3208416520227058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6733309279906194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7121851438664135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9097121001586297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7215728061766697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3536337925994992, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3880794701408044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7755395859758634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.97160065943216, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6586078008803573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7287019094789717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6883932625189333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1257577003879877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17819674316468642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.548575072624518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.517098134033087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3101010973672245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2317210908170448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.88435194454924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8996232548685357, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6733309279906194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.145097417329529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4028849065749425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.486310657074572, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.709435210808073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.5739802522739708, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3880794701408044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7755395859758634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.39626808773722, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6586078008803573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7287019094789717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6883932625189333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.858166617581238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11595235372031233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4960336937827292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.517098134033087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1235321320590215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6234948935738693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.88435194454924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8996232548685357, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6733309279906194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8590910315841944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4028849065749425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7215728061766697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1859633337381832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.7672418083136767, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3880794701408044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16648745435407686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.179157917173177, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6383139168566287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7287019094789717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6883932625189333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.858166617581238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11595235372031233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.548575072624518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6554208413948546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.6283852561900707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7256191302074659, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.88435194454924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8996232548685357, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6285703886214596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.145097417329529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7263472753905935, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8449255805898381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.709435210808073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.608129751002368, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3880794701408044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7755395859758634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.179157917173177, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6586078008803573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7287019094789717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1475084250841547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.858166617581238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09089377449698799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.548575072624518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.517098134033087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4422647561524413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8225913805589806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.120088846015583, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8996232548685357, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6733309279906194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6359119962239428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4028849065749425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8696438512326077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7802371458533491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3728955820558395, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3880794701408044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.21463978589894, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.179157917173177, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04840355620022474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7287019094789717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6883932625189333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.858166617581238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11595235372031233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.548575072624518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.517098134033087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4246010936804794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7256191302074659, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.88435194454924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8996232548685357, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27936702098472166, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.145097417329529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4028849065749425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5360611961283706, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7060269541978647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3473131963233984, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3880794701408044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7755395859758634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.255637130766246, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6586078008803573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7287019094789717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5009322665885896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.858166617581238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11595235372031233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5077488318112198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.998259702080883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3101010973672245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5686166586415712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.05666076677549, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8996232548685357, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5586655080940695, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.145097417329529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4028849065749425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6382158230376218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.709435210808073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3880794701408044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7755395859758634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.2528323003895805, enabled: true}
species:
  - id: 48
    best_fitness: 10
    last_improved: 59
    created: 33
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013]
    representative:
      id: 9909
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.1449805075692314, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.4203627275872304, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9149961279624206, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.04771934585666693, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.1081874776616143, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.3657545010240821, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7512407946999291, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.1694738246472116, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4710720863002454, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7399588245006093, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.19207898408895727, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.0616572706991363, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.16482931687489766, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.3097112606270034, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.113194712472782, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.4664807659409371, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0512096540274205, enabled: true}
  - id: 94
    best_fitness: 5.601144851143712
    last_improved: 89
    created: 68
    members: [10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10077, 10078, 10080, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9920
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6586078008803573, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.16637385985745232, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0480064674020553, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.300112656912569, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.12204808592792338, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8287499894423151, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.0371671527978386, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.8465576766315404, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0696429467452286, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -4.88435194454924, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9334653075911399, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6733309279906194, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.145097417329529, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.9695700014159354, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9891575707980942, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.795297092774179, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.4030828752228938, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.2011186284387985, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.2126554056684853, enabled: true}
  - id: 113
    best_fitness: 2.0436425247763763
    last_improved: 99
    created: 85
    members: [10023, 10024, 10025, 10026, 10027, 10028, 10029]
    representative:
      id: 9928
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.4405461867720274, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.34965483971626937, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8575017653737554, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.5265951236855844, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0703969099485622, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.41621266007514035, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6151933554923974, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.23364664940225421, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4165281714847888, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.36368340452368253, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4710720863002454, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.5122244002197132, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8633216065350652, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.4752519233003474, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.23991733686989797, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7764132128441674, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 4.3623485294295525, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.8104430264593399, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5330408200904019, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.2724972051295467, enabled: true}
  - id: 116
    best_fitness: 1.9556806815787922
    last_improved: 89
    created: 87
    members: [10030, 10031, 10032, 10033, 10034, 10035]
    representative:
      id: 9943
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.0853071916817984, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.44226851079954843, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.9879786013510903, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3587219494644074, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1774403153041522, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.37926222208419863, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.671108932249739, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.8465576766315404, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1220286265473365, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.4216752615862354, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.2863607712788143, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.03389354713031373, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7884483723777034, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.3364813486043636, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.26305722382022145, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5453366551222585, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.80573457397236, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.41657330970150463, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.386069100526404, enabled: true}
  - id: 118
    best_fitness: 4.494779098055612
    last_improved: 96
    created: 88
    members: [10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043]
    representative:
      id: 9948
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.7037681920614005, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.10109973651990414, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.4086486061675549, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.700383843458284, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.396362839295733, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7132836116895995, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 4.09815221135647, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7007847177578265, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.0487850982302499, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.4784261897292713, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.2969271034383825, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7847707085713576, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.216333817986345, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7102198518271958, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.3362692903143825, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.676422774653325, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8147317328504662, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.1275139850043039, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.462670527759452, enabled: true}
  - id: 119
    best_fitness: 2.0761427953943477
    last_improved: 97
    created: 88
    members: [10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053]
    representative:
      id: 9958
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.8568411924473676, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3670654386788768, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.1760307328461415, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.171405088215116, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6787003913037046, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.15323258836205766, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.1033279497551343, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 4.133568865357097, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7424190797722297, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5056079243565985, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.1067053888614933, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6322417195220553, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3675122921259706, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.028401209989692, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.4788068716884145, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.14531008133373646, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.388540795594034, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.2626927214181425, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.061057523415160464, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0216964999294942, enabled: true}
  - id: 121
    best_fitness: 5.601144851143712
    last_improved: 95
    created: 89
    members: [10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064]
    representative:
      id: 9961
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6496481561155059, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.049167472028834674, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.4620324525420116, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.370064913266978, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.7022553895975603, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.31270534053224336, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.79493793811667, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5188243979462885, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3403970046463227, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.460911846238144, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.050931909250886, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.1727641212334496, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.262774958784894, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.0656803188964092, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8196498600666993, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6317476471578382, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 4.650322678410461, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8949416425027326, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.557947625436456, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.4046332318101606, enabled: true}
  - id: 122
    best_fitness: 1.6898265817498626
    last_improved: 90
    created: 89
    members: [10065, 10066, 10067, 10068]
    representative:
      id: 9968
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.39250938841977234, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3399820851201854, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4283168610874193, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.3130856485885327, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.1701413426850639, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.2424158125129443, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9326761360539501, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.5677598233479864, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.5461095924734036, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 4.352560603754367, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.22201690614039754, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.6860234594221282, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3988295119647254, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.094458881828691, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7559131958688198, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.025830083185512165, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.5925157102535206, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.1202675175502115, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.1286246300811444, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9460059347791714, enabled: true}
  - id: 129
    best_fitness: 1.6898265817498626
    last_improved: 98
    created: 95
    members: [10069, 10070, 10071, 10072]
    representative:
      id: 9974
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6999362540217615, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.13429768733302877, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.9189111829830654, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.53939488536972, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7538215076265924, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6551136003909355, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7913303629762265, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 4.21924426015445, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0521561679165965, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6783580906571517, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.10798612682666353, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.42687444729231594, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6604681530208565, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.1597079939631603, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.2181818233283845, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.214287392054143, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 5.260364176905099, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8345747003307299, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.636123571088819, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7819631460085337, enabled: true}
  - id: 131
    best_fitness: 1.7898209883170426
    last_improved: 98
    created: 97
    members: [10073, 10074, 10076]
    representative:
      id: 9976
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.053842823354646, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.16948125801673108, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.724493155074795, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.05561994948593618, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.175116842914126, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.548575072624518, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.953666325709124, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 5.037317141258915, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.0835242016065614, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -4.053567080618588, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.0089021092261896, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.12541351755325186, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.38441881529000616, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.349703790627313, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9891575707980942, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.07789481671956344, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8337189433351744, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.1202675175502115, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2491297092354408, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.2802753920861947, enabled: true}
  - id: 134
    best_fitness: 1.6898265817498626
    last_improved: 98
    created: 98
    members: [10079, 10081, 10082]
    representative:
      id: 9988
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.244737851134166, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.19949751258909731, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.129844583215549, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.930510285862047, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8499277362871851, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9876408220868631, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.440095592431242, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.9159679300824726, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9074161613760474, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -5.417725379739752, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.1834514785967272, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9108823230784909, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.11252224456642645, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4788828623296317, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.0937449238466885, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.263148705396121, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8947064712538604, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7338581770592912, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.381056163404501, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.1039727066903953, enabled: true}
  - id: 137
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10022]
    representative:
      id: 10022
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.21374623916023427, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.02692618907998348, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.8004820054545363, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6004043434802302, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9916935604272734, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6808234303001717, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.0371671527978386, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.7210391424376184, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9348665841991514, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.23962159252827941, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.5637415441310865, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.8522877688652362, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.145097417329529, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.0024769750103593, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9891575707980942, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.709435210808073, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.806635982491408, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.3880794701408044, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.423985150787647, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.3932426405468257, enabled: true}
  - id: 138
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10075]
    representative:
      id: 10075
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.6273746360978711, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5508164674538955, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.1909553931636037, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.35753685340053476, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.167970247182183, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3065103253393938, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.208953397984095, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.924131259802941, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.5378654985551568, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.6416954994877275, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.3583534354875324, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.12541351755325186, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.6218247480678318, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.678015486385937, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.661011716774683, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.1633606339840583, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.3658032127161207, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.1686595885846925, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2491297092354408, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.5206474005055846, enabled: true}
champion:
  fitness: 10
  generation: 0
  genome:
    id: 77
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5116859216838241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8167525591906513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9163317872871195, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16529714022441633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6749136867614325, enabled: true}
history:
  - [0, 10, 0.12937915513487908, 1.0078632109897732, 0, 77, 4, 6, 20, 0]
  - [1, 10, 0.1401282301232294, 1.0034318282064938, 0, 100, 3, 6, 20, 0]
  - [2, 9.293765364246578, 0.3472850647726135, 1.2600907940658355, 0, 282, 2, 6, 20, 0]
  - [3, 9.293765364246578, 0.5923216082185674, 1.4814264866575362, 0, 371, 1, 6, 20, 0]
  - [4, 9.293765364246578, 0.44428168981683347, 1.0965728946658564, 0, 400, 2, 6, 20, 0]
  - [5, 9.293765364246578, 0.5810445981704556, 1.445308639226293, 0, 500, 2, 6, 20, 0]
  - [6, 9.293765364246578, 0.5283001210563395, 1.3124709770308443, 0, 600, 1, 6, 20, 0]
  - [7, 9.293765364246578, 0.3323588763403006, 0.9853829681907997, 0, 700, 2, 6, 20, 0]
  - [8, 9.293765364246578, 0.43098274194551733, 1.0066076778064255, 0, 800, 2, 6, 20, 0]
  - [9, 9.293765364246578, 0.43038192803997677, 1.044676819956558, 0, 900, 5, 6, 20, 0]
  - [10, 9.293765364246578, 0.5650725262568735, 1.1116722644682884, 0, 1000, 5, 6, 20, 0]
  - [11, 9.293765364246578, 0.8055579741346958, 1.0846927061751237, 0, 1100, 5, 6, 20, 0]
  - [12, 9.293765364246578, 0.7219541801618733, 1.2489749558776917, 0, 1200, 5, 6, 20, 0]
  - [13, 9.293765364246578, 0.8013148693485269, 1.163301967307828, 0, 1300, 7, 6, 20, 0]
  - [14, 9.293765364246578, 0.8079460666663727, 1.1602181190346137, 0, 1400, 6, 6, 20, 0]
  - [15, 9.293765364246578, 0.6876115017820329, 1.1218684577966112, 0, 1500, 7, 6, 20, 0]
  - [16, 9.293765364246578, 0.7997681205331374, 1.2926661541462445, 0, 1600, 9, 6, 20, 0]
  - [17, 9.293765364246578, 0.6805121245540157, 1.0706556649560264, 0, 1710, 9, 6, 20.01, 0.01]
  - [18, 9.293765364246578, 0.5879915411292418, 1.0688253510083703, 0, 1800, 11, 6, 20, 0]
  - [19, 9.293765364246578, 0.8563514877447098, 1.1186709289527554, 0, 1900, 12, 6, 20, 0]
  - [20, 9.293765364246578, 0.9377096737538215, 1.1625547960623324, 0, 2012, 6, 6, 20, 0]
  - [21, 8.003762125507365, 0.898331895892606, 1.3041576570167197, 0, 2132, 9, 6, 20, 0]
  - [22, 8.003762125507365, 0.8063711294717945, 1.1856503010809125, 0, 2226, 8, 6, 20, 0]
  - [23, 8.003762125507365, 0.7258762753915358, 1.06360002534818, 0, 2300, 6, 6, 20, 0]
  - [24, 8.003762125507365, 0.830569612558316, 1.1458077323312472, 0, 2415, 9, 6, 20, 0]
  - [25, 8.003762125507365, 0.8131750100835782, 1.2670582855096704, 0, 2520, 10, 6, 20, 0]
  - [26, 8.003762125507365, 0.7655394907100501, 1.2421007654631964, 0, 2608, 10, 6, 20, 0]
  - [27, 8.003762125507365, 0.796613839905061, 1.2024825540268451, 0, 2709, 9, 6, 20, 0]
  - [28, 8.003762125507365, 0.7357261470049035, 1.199674817470778, 0, 2811, 10, 6, 20, 0]
  - [29, 8.003762125507365, 0.7686458304400517, 1.225424772752726, 0, 2913, 11, 6, 20, 0]
  - [30, 8.003762125507365, 0.8143482480501902, 1.2138517938437487, 0, 3008, 10, 6, 20, 0]
  - [31, 8.003762125507365, 0.8036082767577024, 1.2145144220213209, 0, 3108, 11, 6, 20, 0]
  - [32, 8.003762125507365, 0.6514680640078125, 1.2070376040845505, 0, 3205, 10, 6, 20, 0]
  - [33, 8.003762125507365, 0.7706569879049308, 1.2890580572410277, 0, 3313, 11, 6, 20, 0]
  - [34, 8.003762125507365, 0.7499261019481172, 1.2189040223605903, 0, 3405, 10, 6, 20, 0]
  - [35, 8.003762125507365, 0.8441765124999683, 1.244578332296092, 0, 3583, 8, 6, 20, 0]
  - [36, 8.003762125507365, 0.8193412892531658, 1.289238058175419, 0, 3682, 8, 6, 20, 0]
  - [37, 8.003762125507365, 0.8443384979024703, 1.2389992614802274, 0, 3787, 7, 6, 20, 0]
  - [38, 8.003762125507365, 0.7967623448121932, 1.2324280718665925, 0, 3868, 8, 6, 20, 0]
  - [39, 8.003762125507365, 0.753490683775132, 1.3127181605061502, 0, 3964, 8, 6, 20, 0]
  - [40, 8.003762125507365, 0.7422269490210841, 1.3178608650426544, 0, 4068, 9, 6, 20, 0]
  - [41, 8.003762125507365, 0.7738644754618865, 1.2585953109049637, 0, 4145, 8, 6, 20, 0]
  - [42, 8.003762125507365, 0.6994169853438765, 1.1955397671976373, 0, 4225, 7, 6, 20, 0]
  - [43, 8.003762125507365, 0.80454545632427, 1.3223041595689973, 0, 4327, 10, 6, 20, 0]
  - [44, 8.003762125507365, 0.860300506642768, 1.3912893655762406, 0, 4426, 11, 6, 20, 0]
  - [45, 9.949147863717753, 0.8169364535979061, 1.5982863482783938, 0, 4529, 8, 6, 20, 0]
  - [46, 9.949147863717753, 0.9184272951738365, 1.7212151585870794, 0, 4626, 10, 6, 20, 0]
  - [47, 9.949147863717753, 0.7145591738388032, 1.427107980543173, 0, 4712, 9, 6, 20, 0]
  - [48, 9.949147863717753, 0.7926221349507457, 1.4477173916013313, 0, 4816, 9, 6, 20.01, 0.01]
  - [49, 9.949147863717753, 0.790544192136539, 1.3973990071792957, 0, 4911, 8, 6, 20, 0]
  - [50, 9.949147863717753, 0.8432080939791545, 1.3885259264607015, 0, 5017, 9, 6, 20, 0]
  - [51, 9.949147863717753, 0.716133099141614, 1.3745957606296089, 0, 5113, 9, 6, 20, 0]
  - [52, 9.949147863717753, 0.8172776702370851, 1.409106457748373, 0, 5215, 10, 6, 20, 0]
  - [53, 9.949147863717753, 0.8399102214861764, 1.3742735337042804, 0, 5317, 12, 6, 20, 0]
  - [54, 9.949147863717753, 0.8859802713620709, 1.3722489808129337, 0, 5410, 9, 6, 20, 0]
  - [55, 9.949147863717753, 0.9365748092968995, 1.3986185226404166, 0, 5515, 10, 6, 20, 0]
  - [56, 9.949147863717753, 0.7861507711316726, 1.42084839400567, 0, 5609, 8, 6, 20, 0]
  - [57, 9.949147863717753, 0.8952486994047447, 1.5007243811861977, 0, 5718, 11, 6, 20, 0]
  - [58, 9.949147863717753, 1.0211941109472742, 1.468181038627455, 0, 5809, 10, 6, 20, 0]
  - [59, 10, 1.0682369859177825, 1.6643388398933547, 0, 5910, 9, 6, 20, 0]
  - [60, 10, 0.6847215338448472, 1.2288101692768914, 0, 6000, 7, 6, 20, 0]
  - [61, 10, 0.8538031575011479, 1.3369586502567963, 0, 6100, 8, 6, 20, 0]
  - [62, 10, 0.9357722441377114, 1.53818942308489, 0, 6200, 6, 6, 20, 0]
  - [63, 10, 0.9717217510725328, 1.7322030286483203, 0, 6300, 7, 6, 20, 0]
  - [64, 10, 0.8570454390778045, 1.6870449298686545, 0, 6400, 7, 6, 20, 0]
  - [65, 10, 0.8064265837516771, 1.434261432973694, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 0.8308253985048243, 1.63334644201726, 0, 6669, 10, 6, 20, 0]
  - [67, 10, 1.0051219501654425, 1.980239145972671, 0, 6767, 8, 6, 20, 0]
  - [68, 10, 0.9526861387645278, 1.827466006863583, 0, 6855, 11, 6, 20, 0]
  - [69, 10, 1.052514044276773, 2.0569415093491044, 0, 6947, 10, 6, 20, 0]
  - [70, 10, 0.7078330765998566, 1.6021449618084742, 0, 7038, 10, 6, 20, 0]
  - [71, 10, 0.7240296505474427, 1.3177335017127099, 0, 7157, 10, 6, 20, 0]
  - [72, 10, 0.9936489288216325, 1.7348928292661805, 0, 7248, 9, 6, 20, 0]
  - [73, 10, 0.8050547557646469, 1.6393123509085572, 0, 7348, 8, 6, 20, 0]
  - [74, 10, 0.8746695026995305, 1.7344591839244836, 0, 7447, 8, 6, 20, 0]
  - [75, 10, 0.8007576239913611, 1.8574464696089412, 0, 7519, 6, 6, 20, 0]
  - [76, 10, 0.6962520018073042, 1.5975059323973733, 0, 7626, 6, 6, 20, 0]
  - [77, 10, 1.0701490982770157, 1.9926225452784285, 0, 7700, 6, 6, 20, 0]
  - [78, 10, 0.847626931581799, 1.7251674414508846, 0, 7800, 7, 6, 20, 0]
  - [79, 10, 0.6355130137794083, 1.65870015222933, 0, 7900, 7, 6, 20, 0]
  - [80, 10, 0.5467291234870365, 1.4288300999454615, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 0.635537497009042, 1.4530189209177158, 0, 8100, 8, 6, 20, 0]
  - [82, 10, 0.8085601902542132, 1.7141288931917278, 0, 8200, 10, 6, 20.01, 0.01]
  - [83, 10, 0.9879326018725001, 1.9665515251360326, 0, 8355, 8, 6, 20, 0]
  - [84, 10, 0.9074680586245988, 1.9391519945933249, 0, 8444, 3, 6, 20, 0]
  - [85, 10, 0.6840160677364735, 1.5394525555713565, 0, 8500, 4, 6, 20, 0]
  - [86, 10, 0.792089179639089, 1.6309776768725102, 0, 8600, 5, 6, 20, 0]
  - [87, 10, 0.8107371124440954, 1.5707594831751859, 0, 8700, 7, 6, 20, 0]
  - [88, 10, 0.7609517048386814, 1.6515662946354983, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 0.7753531052015483, 1.5741803824465397, 0, 8900, 11, 6, 20, 0]
  - [90, 10, 0.7548372047409018, 1.5832613682886933, 0, 9000, 11, 6, 20.01, 0.01]
  - [91, 10, 0.9767245300556947, 1.8522858812620187, 0, 9100, 12, 6, 20, 0]
  - [92, 10, 0.8794528059273271, 1.7728134774887265, 0, 9200, 11, 6, 20, 0]
  - [93, 10, 0.9488634263000655, 1.6919041708876579, 0, 9300, 12, 6, 20, 0]
  - [94, 10, 0.7933503507562388, 1.5392846634956794, 0, 9400, 12, 6, 20, 0]
  - [95, 10, 0.9573262296410197, 1.7358519832990125, 0, 9500, 12, 6, 20, 0]
  - [96, 10, 0.9217926403931354, 1.6330420830257788, 0, 9600, 13, 6, 20.01, 0.01]
  - [97, 10, 1.0485679420566458, 1.6515110409821172, 0, 9700, 13, 6, 20, 0]
  - [98, 10, 0.942440188173853, 1.5895073609681944, 0, 9800, 12, 6, 20, 0]
  - [99, 10, 0.848084342029162, 1.5324449946229386, 0, 9900, 12, 6, 20, 0]
# checksum 8e9e341fb1f472a8
