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

rng: 4334251432120975065 12050110480709587323 8413943357963098298 8272026964413220116 17970709382265625097 11825999215501081118 9986965950676068557 6514009859306965626 5102182063799530998 4690383982241205697 7641394346512040477 14148608969327111519 10646014160891471777 13899560399237266205 15739901884218647101 16245295113231307321 3411863493774896326 14280472007006694085 15599233640940466960 4079882607585811091 8211905839707382150 10909749264487783340 11155234138030000080 16763214031247235909 14855570115168746142 9901178843547025836 12956036514772224721 15743437376587164747 12985689817365374784 15949237060332903816 9884580829862172157 15316568298957175550 11716336521523940737 13353219191183061924 1165267986048836066 9143090296746691273 7776590582193412614 5419131897596596297 16354276720567127626 1983247447995857436 18367048249545470330 2262261648277477362 1342353010595256151 6759351885851423503 12422204332337926175 7884361962162730240 5757498233135567450 15599499910473405862 17553897065226654311 12184696743808971654 9829962971256760645 9358596308869042499 14361853136416704762 16247511118120666495 15622840668284827729 15991262914403612999 14123527027486050350 13423448458288674542 4976705828160163936 3766203047332885186 4859428370377561743 18251653265693383920 16002959018344447047 9245880647735597749 1757661758229483385 9769244000127251135 4149131628376335180 10528751833273528223 17246319683179113100 5089537825235166682 12744056343516092654 11229068449613205331 1796616270555734832 1841228832113322228 13525354354391959332 6039810664718905100 14131624079074561039 260915963853506949 13251248913618436803 2393035550450574790 6453436028252900466 16515160456060079412 18278515611283084277 4109411426827443405 9894730118658684716 1340061634149149895 3962201336510099769 12779246514710525150 16576820470214343666 13361817882842218484 11574941576303051364 1679771148227456394 6089448588287599332 16009680867438779646 16795679968554524756 15501132082837334804 12213348427072727853 9831485834753547112 5701903997591413315 3761656944086467618 13512972015999674054 982318469863508844 660729970092575453 5221732332873868978 16778761751552313791 5367232042533295831 7566354258701879506 5421257394883694643 1327183915062725315 2453301357218957011 9913187961875323692 2036306167706731150 15368747115003692561 4006578980840273173 8150897216206284992 10586087279235535471 7607740175903336210 17126411158773978676 4923878250038032391 9859109627482171100 14596572130372617743 9079541306494965094 2560172413043340520 15656265588047535177 3684077408324306226 313639352044741647 7271604735279372882 3105255012026740857 14436378629678466926 680620542603475934 9631729530501935862 3594706345866178079 16838292417755281502 17372015650892376703 4255672274340176176 11235015675426302394 5409114118272110993 3735027924331459408 11402012915218499315 17461916175382332201 5208047662531108969 5723135277872125720 18419343270148820702 3801313856673336356 3953914660032029928 11484711859646645237 6047156889908375057 293796660990764831 655630607474808252 11660911455703454180 15763880507716595274 4084243588357336976 11273154887122125261 14650901330751681597 15057624298846070287 11703255309108081138 13278213294305214602 14521525088650554257 18355945100943906368 3185169644285413083 17044335612787086140 12681425329771460176 16986402481367593565 5347428057610187503 10316986078646352169 2456788177028394697 11304587052226693069 17330448319001135830 3361236386976455260 10240185288923079986 16930219816540140948 6793265803715234083 1773298516099430376 5204567014069935065 11835407022492094095 7832005278292050168 299588654788732770 4291197363589924057 8680629784441344967 5528822743705250448 3882698001589067047 9671558010954897257 5832284896822903230 3187623287403913639 795079767303900228 11754286487340324304 14508156125871041138 14054858127687440263 2826811687796414645 15095827704262560064 10492401617702448071 15999784795419039480 7860398021197144814 15776870121930536282 13946554149207307469 11661282420996957000 16615968922903354646 15241086206520551171 7853070262251490228 14304785522619373422 7238148776242535255 12156447087930744766 8872182732621194472 11482227913015565891 16664576604477057552 11189132836490869301 12470827509806485025 4015996817215527570 9103437625797999477 17627885340648942878 12743488937167931893 12144630676502996374 2521376393242239360 17053626319740764423 9576184244729502656 17077172834524537647 10466174877650675976 17300301710842167524 16549161592453210424 4711990296514372000 9279203943421992385 3086263899644830734 7528307309416949439 10728647507298452327 11866716169384541988 10835626807273876628 5648369565416522835 12961390645116344874 5226117646527139880 9670113698456401362 11759561283790731148 329179145115287192 3595603071275576745 3825767008151744971 8322829903262400376 3352308773266615557 9279897216011385651 13716599537531279261 8727610733574885929 2347604360518719601 4838676221824823704 12384380039145413608 11778088174842802707 12052832409207119880 11664652031960204680 288298728872817450 14925111340283361229 10211954416568689442 5585293661661215390 6952141113315598838 11095841478311581430 17227295494900635828 5009898287918529941 742199380405447646 18268628451882829778 2521916308424088337 14381068631564526428 10541796300640776719 9836477089837625266 11224527338813119866 60599055490988105 14013917400693303940 16570325144410008682 11692016007907018740 10838483967939479292 8356397002379837252 16708688170036669799 9625592874579384996 3810378915579628276 13864887803380396108 6752713456517368213 13845839038500753021 6972842137339658418 10166622130049456196 15460899216175321268 7874041616173784229 2671039589708953408 6257158181752442791 15731161528374538695 5222586555652695497 9086349923043332406 4041463376402050787 1615300740839922452 9379640293244784088 3654492938559021671 12295940033103533234 13477972379916088406 4631878199513015949 10101865656917059168 7325352894754180361 4236159183146352689 13147674728081578448 5462829092579177842 2212068368794691841 12762293857958135852 17704202136136708122 1827200133945692829 14718231554242187622 12546960182862141706 11356664060470878648 7262721842234521908 7892252254716128747 14524650338168153598 8531426144772683360 17837344897019691031 4050860079387725212 4650608166223772788 11427716451595194294 7290532224219246618 12165806766369365817 2325962674917658860 3341338103390885751 84
next_genome_id: 10000
next_species_id: 245
threshold: 6
innovations:
  next_node: 16
  next_innovation: 34
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [0, 12, 26], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [1, 15, 32], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 14, 30], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [3, 13, 28], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 7, 21], [10, 5, 23], [11, 7, 25], [12, 6, 27], [13, 6, 29], [14, 7, 31], [15, 5, 33]]
  splits: [[0, 5, 10], [0, 6, 12], [1, 5, 15], [1, 7, 11], [2, 7, 14], [3, 6, 13], [3, 7, 9]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5704946237063373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2173315838881521, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0857920760100108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6068164552124361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1021029186039577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3365429721688146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3274634827425156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9447578863557627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1799739582441391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46705174136457667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8083179351236338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4373561605045058, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6529321398734007, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.840999699721321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.26466859753421756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6159030327464001, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.174988400626304, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9661227556666458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9162996099972682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06611946716020388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4251677221201664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4672010031624423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1856705998284867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7290149370416512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7104804250761458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5992683753876067, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.583487644305299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8114237028022115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6060262480648607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08998962415841616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4710222404921227, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5353339670313915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7087300474635952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7384119775595747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7747995343118264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8244778008121649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8083179351236338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.380455320055876, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6529321398734007, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.26466859753421756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.079484641410653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.174988400626304, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16190061794345686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4314650199628387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0793730224451466, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2714421198404855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06292842284152712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726810774571927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7717236331236461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38311003178897307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5508527754859169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5961974681305255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6541467485446728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.388022577245838, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.495492460035996, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.652703208426512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8000329592056499, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6664358132569179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2890624652909661, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09360894879885853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.717736058354821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17586928829738524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.025874224892079578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7087300474635952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2851901798519028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18156209787532962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8900122919426261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10359475728920375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22063392023738057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19399434686510597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2772725167004941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.241586933955917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.542248905563834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8875084878953041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8726701928207664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8669966117017589, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09889108593446316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45517047155999973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6112533519797398, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39910971553153785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5799433033073672, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08675225141332099, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0714307344835745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4423056668842134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38311003178897307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5275784957985785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5508527754859169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5961974681305255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6541467485446728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9919503993673309, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.810714421322554, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.728017743900685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8000329592056499, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10184147382700787, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5150097268458651, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3205445487723208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.758058590570298, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9694556709531434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17236205261933052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46904872102311773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45795204997962574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3602359606435361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0000362848147297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8244778008121649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06819893368936636, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.031186800359729, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.079484641410653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24937676895469868, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4032930453567341, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4314650199628387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1924515392038415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9319633720873073, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1747465121181722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18592029761745077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49267444115847736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4154989826263902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32020088342550523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04051778700798825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20707865691184257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17963843413077996, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.917819871744167, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0591662811384453, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3145717007947513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.253154033963157, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2763117223826053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5269423994428785, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8821448312899778, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2130824306925883, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0118316551900457, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7456188605723024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1342944311273262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.535639098402704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8900122919426261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10359475728920375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10195831026794724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2772725167004941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.832202424273384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.542248905563834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0857920760100108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.426946744738964, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35627024436996657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6526605021895238, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17393976925163812, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.541532241636955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7601783509005088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.285403943154875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0263770932089582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49267444115847736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1598776663904519, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32020088342550523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04051778700798825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6168287095103406, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22837702206282062, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17963843413077996, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.849000551791299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12343893337767264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8949917549007258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2359402215919113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.878406840452532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8821448312899778, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2130824306925883, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
  - id: 9911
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8950419057744758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7087300474635952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.535639098402704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13597765720894395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10359475728920375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7493320729456934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.780450090281946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.292185298968703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.832202424273384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.542248905563834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0857920760100108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2078572601962916, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.343602875103034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8144052559389554, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6526605021895238, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17393976925163812, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3659543154404774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11945605095052914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4176371815700305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5943267625971345, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.828346670752391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4705153980489911, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20529118548965775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0248901514766615, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7174589133590481, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18440168705571325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.849000551791299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.821102876553237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9501408282171706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5122372853777728, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.695871923783391, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.086662769761364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.510228399524643, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9315677336511479, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7919237751343098, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4612120377065415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06292842284152712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2851901798519028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3182603381952336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4423056668842134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6979188151748004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.525393966134519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5508527754859169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3064907730150157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6552150354397004, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.241586933955917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.989008414785787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8875084878953041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.817177970284899, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8726701928207664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.242832323143883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35030862402455215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1517545644870417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45517047155999973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23587034165542026, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2315242032898308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6336584224775001, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0236603720072068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3316889139549881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38311003178897307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7557361726051193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8244778008121649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9304366957606816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5811452238209436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.769900384862074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9763575857994697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8448390394579297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5495037071319862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4314650199628387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9319633720873073, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8950419057744758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7087300474635952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2851901798519028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.034585493249177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.384821570617626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10359475728920375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10195831026794724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2772725167004941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.832202424273384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.989008414785787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0857920760100108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8474681769767358, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8144052559389554, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7504655639292908, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17393976925163812, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.104721777101908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49976110453689887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5488541976017474, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31404323237538473, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5943267625971345, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.828346670752391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.530928842353364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1972110210578517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9304366957606816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1250803101791156, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.495492460035996, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.00047966719149794557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1663957930004203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0980927229061832, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9784597884882923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.758058590570298, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14280278295234639, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23587034165542026, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.229784014564509, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8451618734594688, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.008164143986415295, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3316889139549881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4154989826263902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32020088342550523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7352036458642126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31986297483756254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9906861280588994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.795156897639047, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.257832632061483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12343893337767264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0317020313667187, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8448390394579297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5495037071319862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5456010421267565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.649637150253036, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8210763825825661, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3852208309445144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.76112762727304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11223071599945944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.572730891683143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6068164552124361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9365634973227106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.67412890635756, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8950419057744758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7087300474635952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8900122919426261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10359475728920375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10195831026794724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.104322401821916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1815892569394593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.832202424273384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.840999699721321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.018586016769927688, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37421386897371123, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.174988400626304, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7544625423207273, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1747465121181722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33526441850004485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4176371815700305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5943267625971345, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.828346670752391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05433298991124488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06207915566091082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47637057405192573, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0299328140424704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.833701944651463, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8114237028022115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9146642535998184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41812125970358305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6060262480648607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1926909650376127, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8051542101904142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.348030026116675, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6165430988647884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8036651390196043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.873532398000823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.011223011869720079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5704946237063373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9065573822707078, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.11039553353099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2563728931088184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8433394880971261, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7227282742946853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0525806743171484, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1284606321040453, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06084533497406956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49267444115847736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4668314186678822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10195831026794724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.832202424273384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.048363911203722, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0857920760100108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1967498761454904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3420028208776363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2359402215919113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.38322373921646213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1785296613285593, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.980855205099512, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7499570839228119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7087300474635952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3916336271078198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0263770932089582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4196567908083186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4952510823007078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29963905482213626, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04051778700798825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33897023466663956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.832202424273384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.849000551791299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0857920760100108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8949917549007258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11956648607736686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8144052559389554, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8821448312899778, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2130824306925883, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17393976925163812, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2798088148829598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7199831235452441, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5298083519313328, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.384821570617626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09109608755827198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6552150354397004, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.241586933955917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.681475929803793, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.817177970284899, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8726701928207664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.242832323143883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11594995636765254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1517545644870417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8284892254016348, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8385353296035207, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8975887053350652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8451618734594688, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.017911502613556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726810774571927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7874380039567601, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0027676754905501255, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7569981703645634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28396380380790465, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1250803101791156, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.257832632061483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5646407565841826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.616091200258025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44306448478259836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5978470439142208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4314650199628387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8908499539592538, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42294922476669106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.933184249077851, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8203113546527896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10927114816375993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.015966261392407144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08155867706850739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0593429065966211, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4847602068342114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22459164392430656, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.968277340922261, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.432663405927789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6620397455165077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17398648873159706, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3516064800379206, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1526174167780071, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5326915022468661, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2315242032898308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8451618734594688, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31836862965863233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2768120883797195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38311003178897307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8244778008121649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9304366957606816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.795156897639047, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.175334066168455, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.031186800359729, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3168090464091438, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8448390394579297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4032930453567341, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4314650199628387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8908499539592538, enabled: true}
  - id: 9928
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8950419057744758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4952341049463178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3459780400050223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.75956383242715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2676496343941204, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6140775355647332, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10195831026794724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43483558625892194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2772725167004941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.832202424273384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.542248905563834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.432663405927789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6620397455165077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.426946744738964, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3516064800379206, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6526605021895238, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0189584104161718, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1021029186039577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7087300474635952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4212954781024686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1799739582441391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33451858914641186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8083179351236338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7569609372903163, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6220266117527424, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.898358545295703, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2228740552568087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6159030327464001, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.174988400626304, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1497713881988703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0923648694316717, enabled: true}
  - id: 9930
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3633709665919116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06611946716020388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.535639098402704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8900122919426261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.146472517550951, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17386918740530816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06207915566091082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9603622370648335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2772725167004941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5992683753876067, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.720643679782902, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0857920760100108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8114237028022115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.426946744738964, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8220813738300186, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08998962415841616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09585098752638083, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4612120377065415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06292842284152712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.023873393801368, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.034585493249177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0164751936655474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5929529839372838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3498591960381041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08058327632366355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9304366957606816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6552150354397004, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.241586933955917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.495492460035996, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.221398862352998, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.817177970284899, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31379884116221946, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8491964791759297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11594995636765254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.758058590570298, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.733491403316878, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8385353296035207, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7641723184036052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7087300474635952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.535639098402704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8900122919426261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5929529839372838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08885038712360374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7080434353696912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2772725167004941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9065573822707078, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.917819871744167, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0857920760100108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9550432168284407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.11039553353099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37142004716206234, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8144052559389554, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4314650199628387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3753057420562427, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11945605095052914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7299733145595049, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3795337338756549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5943267625971345, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7986980171257205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7143487126227765, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5481818201557953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0248901514766615, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47637057405192573, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.959160245089925, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.849000551791299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.821102876553237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9501408282171706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0690182774584056, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.43717605276904825, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9784597884882923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.510228399524643, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14280278295234639, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7919237751343098, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6596282559378391, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2851901798519028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0236603720072068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4834699180004134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.015966261392407144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.635270585437053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.40326479028859874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4847602068342114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3871471198042088, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.989008414785787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8875084878953041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5457840907057694, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.639989004371987, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.242832323143883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8144052559389554, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1526174167780071, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45517047155999973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4491913181491085, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8975887053350652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30140929578625136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.233865941816562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0236603720072068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4834699180004134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4154989826263902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32020088342550523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04051778700798825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31986297483756254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20707865691184257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7152725000785384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.849000551791299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12343893337767264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8949917549007258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7129998112815359, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9541945626505601, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17697780183563483, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.068533525370297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7464045245591897, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24107512984846746, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1021029186039577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7087300474635952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6919153992185172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7689710676010069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1799739582441391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33451858914641186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8083179351236338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6541467485446728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9919503993673309, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.285085198810662, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.652703208426512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7391902824976455, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6664358132569179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3191783317634893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9327424878797128, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9661227556666458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07495697105381932, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0404299366848742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06292842284152712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.017911502613556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726810774571927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4423056668842134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.01711546993040819, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5289799504042114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5508527754859169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9304366957606816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2616034044001412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3584230488007991, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.495492460035996, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16217214851355866, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8000329592056499, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44306448478259836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3205445487723208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.758058590570298, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1809194669049471, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8951827588667094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9626971775708869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2856029735529771, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6919153992185172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4196567908083186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4154989826263902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5555531875889126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4699193656039602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20707865691184257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3831436251808236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.849000551791299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.652703208426512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4995231345682909, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2763117223826053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6112681685032931, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.717736058354821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9393907772582984, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5799433033073672, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6919153992185172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8180842618841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5043080541415661, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4677517854653175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8244778008121649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9304366957606816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6541467485446728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.496695417900763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.683509452017522, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.652703208426512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5451832128179195, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4032930453567341, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19487478328755442, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1924515392038415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8950419057744758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.173558478675231, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0236603720072068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4834699180004134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.015966261392407144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4844503875667415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3254347638266085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2772725167004941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3871471198042088, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.237334841130313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8951522533206745, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5767975560605796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6956236718569204, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8144052559389554, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6526605021895238, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4580605975819938, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17393976925163812, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8950419057744758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7087300474635952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.535639098402704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4449033362810657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10359475728920375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35551766993107137, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5961974681305255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2772725167004941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.506990663968192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.683509452017522, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3783964271801805, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.296253805554734, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.426946744738964, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6112681685032931, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9345720591851749, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9694556709531434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9896203886152886, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8975887053350652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6793867444441201, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0236603720072068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3316889139549881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7352036458642126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0018790694300703237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0608028998384866, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.257832632061483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8280754646640096, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3168090464091438, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.664526889984629, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04094944400970868, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5495037071319862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4314650199628387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2395043754392778, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0487681253314074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7709206904343846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.535639098402704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7078864041874545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7106500993992295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08112653301575337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10760968260765313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3852208309445144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.461419923448121, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0857920760100108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.462364026477867, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.28402110474784825, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2259905289490782, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6526605021895238, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07394701480478355, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17393976925163812, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5660087128620691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17211799524810678, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5386639250048768, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3602359606435361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4731329163155017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05999328647215882, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17039980233271534, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.508516111916415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.577685668513509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.131209730116862, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24937676895469868, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09308983667197213, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20921001654341925, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9365634973227106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.67412890635756, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1021029186039577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4952341049463178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.229389510563742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4642989927651872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3397237933193865, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1799739582441391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33451858914641186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0593429065966211, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5625555858716216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18440168705571325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.840999699721321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.432663405927789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6620397455165077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.557030452277125, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.174988400626304, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3516064800379206, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14659728633394215, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5326915022468661, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42662733251848983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.029467111931381754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.860637318985587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6998006831046955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0664843721809865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.038729813419213666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06207915566091082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9304366957606816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9065573822707078, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.917819871744167, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8000329592056499, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6222761855110926, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3205445487723208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5282304625255854, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23587034165542026, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.176793270539088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.233865941816562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.013018181949000618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4672010031624423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.015966261392407144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1397341259280806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6453423609760183, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.474456730165292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3871471198042088, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.7132071451725515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.577685668513509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9581167201959846, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7129998112815359, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6468193894852966, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.989864471322704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4580605975819938, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29563550882595657, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7435176784436832, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5786994765690472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08547001781688685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4672010031624423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3602359606435361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10760968260765313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08026375317322709, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3852208309445144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.76112762727304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.577685668513509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8517596288474336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24937676895469868, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8706122740822798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7862231633796342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6986030111255934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9365634973227106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7338813017477706, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.45507414205678287, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4011879962129472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6919153992185172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.274306662529957, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33451858914641186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8083179351236338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6541467485446728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6529321398734007, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.840999699721321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.652703208426512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7391902824976455, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6664358132569179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.174988400626304, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6112681685032931, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.717736058354821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9694556709531434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8975887053350652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6954215318166236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8338531852989017, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0236603720072068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3316889139549881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8244778008121649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3164500548006083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6077989929260519, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9641782470072431, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.769900384862074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.079484641410653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0960203533396442, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5495037071319862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4314650199628387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8908499539592538, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.541532241636955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15829780511432068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0263770932089582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4196567908083186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4154989826263902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5249978681349765, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31986297483756254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20707865691184257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.832202424273384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.849000551791299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12343893337767264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8949917549007258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15372653303630301, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2763117223826053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8144052559389554, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8821448312899778, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6165430988647884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5519166341661101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6998006831046955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0664843721809865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9266885104902935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08437449894751173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07511145324657376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5992683753876067, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.917819871744167, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8114237028022115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4209289741867597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14086043130448067, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4556776943153149, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4710222404921227, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1747465121181722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06611946716020388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.169147505370942, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.049916176374091, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4672010031624423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06207915566091082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0563161422884626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.805086524690761, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8114237028022115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6060262480648607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08998962415841616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8931966907942412, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6183866555039117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.45515235454146175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6888808774701374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5992599295971868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5704946237063373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1540768409561622, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.674244266266142, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1393217114167773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3349971629469124, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2934061388718052, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6068164552124361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0674160582512324, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5799433033073672, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6919153992185172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7689710676010069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.736769501126892, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5555531875889126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7409282408399509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6541467485446728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6517569366280869, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.683509452017522, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6731897827563356, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7391902824976455, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6664358132569179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2890624652909661, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2336471631385733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7996466554529568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9694556709531434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.599772201552982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5148687538376225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0236603720072068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3316889139549881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24608777974389667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7352036458642126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.795156897639047, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.257832632061483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.769900384862074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7309251827169057, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8448390394579297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5495037071319862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4314650199628387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.639171888951481, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1747465121181722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0016936390954876, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.285403943154875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.088577035726752, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24871558672601335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7500405096428013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.033044479480937, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18440168705571325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.917819871744167, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2929851276538963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3122265302667016, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44306448478259836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6614147969947695, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.878406840452532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7134395542230021, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5115589136816404, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5326915022468661, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.766264643012079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24576754420750155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2851901798519028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.034585493249177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.384821570617626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5929529839372838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28280593499881224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08058327632366355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19399434686510597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6552150354397004, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.241586933955917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.989008414785787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8875084878953041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.817177970284899, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4497606420179726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.242832323143883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11594995636765254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1517545644870417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45517047155999973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8385353296035207, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.541532241636955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7087300474635952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1835101072102714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8376169979050315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32020088342550523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1601338769972804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8083179351236338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20707865691184257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7161695874757186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.527344763356263, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12343893337767264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.478441071830223, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.749888673435885, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2130824306925883, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8950419057744758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2324862335839214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.535639098402704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8900122919426261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10359475728920375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2008012656244609, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45461435456188265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2772725167004941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8568306766649294, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.070216172198676, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0857920760100108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5672281471146748, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8144052559389554, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6526605021895238, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17393976925163812, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1747465121181722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5563957938807927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3762604126797988, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4672010031624423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.126735999620032, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06207915566091082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5992683753876067, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.3352498842005165, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8114237028022115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6060262480648607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08998962415841616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21665252347426384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4710222404921227, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4672010031624423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21141792077597749, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3017141572673454, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10760968260765313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0593429065966211, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4389353023954136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3852208309445144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.968277340922261, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7972949817019828, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7770724280690933, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8706122740822798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8555285409112876, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9211451199403771, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5326915022468661, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.31365725374296716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2397558177129373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.017911502613556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6368630408725493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2370844300000368, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1799739582441391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5508527754859169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1018448966102956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.380455320055876, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6529321398734007, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.706623765764646, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1356516932278341, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44306448478259836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3205445487723208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9661227556666458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.506983004182068, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23587034165542026, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4672010031624423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3602359606435361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10760968260765313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40822636220603625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13939214748964468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.76112762727304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.577685668513509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8517596288474336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30658770416540737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.057878202567733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6986030111255934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9365634973227106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8437420136321636, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8975887053350652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0236603720072068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026068613919254913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3602359606435361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7352036458642126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6095652934423035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0355008918673023, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.795156897639047, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.257832632061483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.769900384862074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8517596288474336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8706122740822798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5495037071319862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7489080877575411, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.67412890635756, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4952341049463178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.088577035726752, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3602359606435361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3102938677497008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0593429065966211, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7710329151333367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18440168705571325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.7234461467247146, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.577685668513509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8517596288474336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4378500860677771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8706122740822798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4677184726590224, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6986030111255934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9365634973227106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5326915022468661, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2185833400427507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.058053736098198555, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15829780511432068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0263770932089582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4196567908083186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32020088342550523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5555531875889126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31986297483756254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20707865691184257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17370786808141103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.849000551791299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12343893337767264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4917899848666454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6906558881722848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6112681685032931, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1951548360238613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9244952151639978, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8975887053350652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8451618734594688, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29466170544645565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3316889139549881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7352036458642126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8786656229350797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.257832632061483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.769900384862074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3168090464091438, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.935593062046385, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2137763191696032, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5495037071319862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4314650199628387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8908499539592538, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1063146047001977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06165980573274392, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15829780511432068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0263770932089582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4196567908083186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4154989826263902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32020088342550523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3647716549196985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45533813393107425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20707865691184257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0991466254784199, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.350450693173609, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12343893337767264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8949917549007258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0507625083445902, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.666151056365818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8821448312899778, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2130824306925883, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1747465121181722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06611946716020388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5076059483447125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9980318976006071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4672010031624423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3278770622975533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3430520300803073, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06207915566091082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5992683753876067, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.805086524690761, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5427211514972334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8114237028022115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6060262480648607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08998962415841616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.29579351731908143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7818658185034606, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3772376441822245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13879791529846108, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3098978477799796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5716643413395461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.795156897639047, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.769900384862074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3168090464091438, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5408740917270074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6118206598930925, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5495037071319862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6068164552124361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5523223710069345, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1021029186039577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7087300474635952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.387654235358615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33451858914641186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8083179351236338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7687667298911893, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7236263438400174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.840999699721321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23145831230587194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6159030327464001, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.174988400626304, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9661227556666458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.615512172873343, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6919153992185172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5776352090473986, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11770557143387594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08058327632366355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19399434686510597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8362664842556138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9919503993673309, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.83609700100804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.907342733118599, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9607522961409776, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8726701928207664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6447890396410831, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5138421627997225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6957419449186013, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9694556709531434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8385353296035207, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9612172085789135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.933184249077851, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7299733145595049, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4176371815700305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2812067964705007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.828346670752391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5481818201557953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37375741345365004, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4847602068342114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3871471198042088, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.3240460820782225, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0857920760100108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9501408282171706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.586513362310787, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.466845516532988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1962684900166018, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.257104699293143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4580605975819938, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29563550882595657, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.235648692033351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4952341049463178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.264267844229634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.034585493249177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1777154114700238, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9699240610255369, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9720582261719612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6552150354397004, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.029421149501895283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.968277340922261, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3481870907676462, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.817177970284899, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8726701928207664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0159832788433114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4468701351738635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1517545644870417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8385353296035207, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5799433033073672, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6919153992185172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7041633114692241, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03355780612829058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5555531875889126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5961974681305255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6541467485446728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9919503993673309, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.449529931766967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0857920760100108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8187809630286877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6664358132569179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4754705615799164, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7404974294811901, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.717736058354821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8950419057744758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11945605095052914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7299733145595049, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.535639098402704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.263798024178198, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06603470218545937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05433298991124488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47637057405192573, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.832202424273384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.393136442220224, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0301719757345185, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0431862156252505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8144052559389554, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6526605021895238, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17393976925163812, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6165430988647884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.039773145998628426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6998006831046955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0664843721809865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8446761998525667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2934180967029967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9440706363979547, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9065573822707078, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.917819871744167, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3699387325322694, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9599909781694942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2563728931088184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9815855597051004, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4314650199628387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30119330384802456, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5326915022468661, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11945605095052914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7299733145595049, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4176371815700305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5943267625971345, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.828346670752391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05433298991124488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5481818201557953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9304366957606816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47637057405192573, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.959160245089925, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.020455141181813, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0493579301894578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9501408282171706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0431862156252505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47401393243672374, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9728045397687815, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4314650199628387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1924515392038415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9319633720873073, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11945605095052914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.874041167415471, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3335253313371121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5943267625971345, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.828346670752391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05433298991124488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5555531875889126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0248901514766615, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47637057405192573, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9919503993673309, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.683509452017522, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.821102876553237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0241874932532906, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6664358132569179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.43717605276904825, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5991888668964492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.717736058354821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14280278295234639, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1747465121181722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07487138462990699, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3847484595002112, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.049916176374091, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4672010031624423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9344748684664266, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06207915566091082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3648722130880215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.805086524690761, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7420818225651549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9110233582530034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6060262480648607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1286332300467156, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4710222404921227, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1141243452661724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7689710676010069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5555531875889126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6351591960383703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9206692356749322, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.04170487338461, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.76112762727304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.652703208426512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7391902824976455, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6664358132569179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4092585769645171, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5276490647518154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.717736058354821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9365634973227106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.541532241636955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04016057505621489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0750812000564222, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5695968146540253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4196567908083186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4154989826263902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0015328925807254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04051778700798825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1549478023209236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20707865691184257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.531968738017728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.849000551791299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.26466859753421756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.936211475031404, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.470113773837896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2763117223826053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.398862851263621, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13886582481061205, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4952341049463178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.088577035726752, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4705153980489911, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0593429065966211, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7174589133590481, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2428542782161936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.576342370836135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.29563763750577, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6620397455165077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.316135714224837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18117497688532258, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0548941227940616, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.38052833441654965, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1021029186039577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2795096943333035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10581401262606188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6270319497421045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1799739582441391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33451858914641186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6521839265305487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7324355781832719, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6529321398734007, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.840999699721321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5368657399539498, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.573739755460491, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6159030327464001, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.174988400626304, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9489719796422015, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.448825903062457, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8799647105815039, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5799433033073672, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2976081602439145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.088577035726752, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7798330460684617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5555531875889126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7554266615520114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9048855747250144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9919503993673309, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.683509452017522, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.432663405927789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6779323237142618, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2890624652909661, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6112681685032931, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.717736058354821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5326915022468661, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1021029186039577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7087300474635952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8010863575417269, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1799739582441391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33451858914641186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8083179351236338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9228754974268416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.840999699721321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9019465422409889, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6159030327464001, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.525897234094934, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9661227556666458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.766264643012079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8928364884416984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.384821570617626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5929529839372838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10760968260765313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.241586933955917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.989008414785787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.577685668513509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8517596288474336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8726701928207664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8554579579891979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6297055893004999, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1517545644870417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45517047155999973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.84739818600075, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5381943652933475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.498262565718951, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9348412517306627, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.1519978636706565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0857920760100108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1963095466249587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12249441472507072, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6361394423191395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8783423259088492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.049916176374091, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4672010031624423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.342368673876205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06207915566091082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5380603673198112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.1256907330022035, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.805086524690761, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6690729179421118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8397375340520878, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8029160179271515, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6060262480648607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08998962415841616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4710222404921227, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7092427799653203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0946371037486464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4834699180004134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.015966261392407144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13147899847415614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4862961474235773, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0011335615747507521, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.7132071451725515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3704598065037867, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7411564600915486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24937676895469868, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.61312056022823, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8957273043412215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2150689909395478, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.647377642477415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.67412890635756, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1794818395397777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11842830893714995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8304255647760637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5555531875889126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5961974681305255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6541467485446728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9919503993673309, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.020946745843064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.652703208426512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7391902824976455, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0782959094730995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3670952033397774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6112681685032931, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.717736058354821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3281478087892302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39759394493511835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.830462195656493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9305769809884159, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.384821570617626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45645455501469245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08058327632366355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7629985853712047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6552150354397004, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0059044826837944, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.989008414785787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8875084878953041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.817177970284899, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8726701928207664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.242832323143883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11594995636765254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1517545644870417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45517047155999973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3708847189978322, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.250408951521204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47100984421566333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9086076957346427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.549396052237465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.05035251209497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1348171605048938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16873342770153432, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.003921698006659424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9304366957606816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7160758556324002, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9641782470072431, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.495492460035996, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9869124777971068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2797413600105916, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3205445487723208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.758058590570298, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.31110290896965764, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8975887053350652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.933184249077851, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2956209298722412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18635516667448915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49267444115847736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.015966261392407144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32282054302923746, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.497911441504937, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02707578879472919, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11516477166264882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.609954652944881, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5238369301267953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44306448478259836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2359402215919113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.445531312258434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1526174167780071, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.571436043419855, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11079131540009157, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06084533497406956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3284324070478646, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5929529839372838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.764253474233068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06207915566091082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07511145324657376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18440168705571325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.968277340922261, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4330196233552512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4589740201767256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2563728931088184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3516064800379206, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4314650199628387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35302208607499697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5326915022468661, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2936009862933378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4672010031624423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3395254017094967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7405303301428701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10760968260765313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3852208309445144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.76112762727304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1387168801030247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8517596288474336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24937676895469868, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8706122740822798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6986030111255934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9365634973227106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4641864861301594, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1747465121181722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.60361217294312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17890441482264446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5261583314017124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10760968260765313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.616489318429704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.912679468090343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.805086524690761, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.577685668513509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8114237028022115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0140555541083989, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.016930806165175, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6986030111255934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6630359859148905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.67412890635756, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1747465121181722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5346799177347795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.285403943154875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.49725944663884647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3335237034406805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4137163150152068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.497911441504937, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16057510020842003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.05295470090823634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.917819871744167, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.054854769933814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44306448478259836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2359402215919113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.878406840452532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1739833838471907, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.19996517415340764, enabled: true}
species:
  - id: 20
    best_fitness: 0.11226952566826745
    last_improved: 13
    created: 10
    members: [9900, 9902, 9904, 9905, 9907, 9908, 9913, 9914, 9917, 9918, 9920, 9921, 9923, 9924, 9927, 9929, 9933, 9935, 9936, 9937, 9938, 9939, 9941, 9942, 9946, 9947, 9949, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9960, 9961, 9965, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9976, 9978, 9981, 9983, 9986, 9989, 9990, 9992, 9993, 9995, 9996, 9998, 9999]
    representative:
      id: 9873
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1747465121181722, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.06084533497406956, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.14511368501855548, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.29642046345836537, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5580525303854796, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.6042727741501337, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2862696657912925, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.11375751896138392, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.9919503993673309, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -4.849000551791299, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7767347523989144, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.8949917549007258, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7491320300443823, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2763117223826053, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0460249019754717, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.540698667234529, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.7919237751343098, enabled: true}
  - id: 234
    best_fitness: 0
    last_improved: 95
    created: 95
    members: [9966, 9984]
    representative:
      id: 9845
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8010533847735553, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8702857034972886, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5392654366742021, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6908347734007405, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2862696657912925, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.11375751896138392, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.9919503993673309, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.11137851709184488, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9242576701137352, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.8114237028022115, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8538125325318422, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2763117223826053, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0460249019754717, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4314650199628387, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5189977645713212, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5326915022468661, enabled: true}
  - id: 235
    best_fitness: 0
    last_improved: 96
    created: 96
    members: [9909, 9922, 9932, 9962]
    representative:
      id: 9862
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1747465121181722, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.06957270445488284, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.010209757149541254, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5392654366742021, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.9004041636468365, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.06207915566091082, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.11375751896138392, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.795156897639047, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -4.917819871744167, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.37475356020855743, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8022690983054226, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.38338073972497044, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0460249019754717, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4314650199628387, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.1323464547586253, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5326915022468661, enabled: true}
  - id: 237
    best_fitness: 0
    last_improved: 96
    created: 96
    members: [9906, 9982]
    representative:
      id: 9876
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.6311270104772777, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.11397105839899475, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.20136176856090632, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.1131759205550732, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.018736111178669246, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5952517380327613, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5961974681305255, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.403531605197367, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -4.383069532219986, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3997246516733455, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9712539930832333, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7572911951972785, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2890624652909661, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.38405342205215354, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5419789745760217, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9694556709531434, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6810261593399685, enabled: true}
  - id: 238
    best_fitness: 0
    last_improved: 97
    created: 97
    members: [9930, 9980]
    representative:
      id: 9852
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.6851419779413774, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5799433033073672, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.285403943154875, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.054953199407386, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.3121056465755598, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.8229260547215065, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.06207915566091082, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.019974037394175137, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.36820732529943445, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.9919503993673309, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0857920760100108, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6324497292333613, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.382051317878875, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.11142763735638828, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.272537916562405, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.1924515392038415, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5326915022468661, enabled: true}
  - id: 239
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9912, 9944, 9964, 9977, 9997]
    representative:
      id: 9803
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.4889887808158697, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.28538041195478936, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.5943267625971345, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3602359606435361, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.10760968260765313, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.37386573800651945, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.7471946169763493, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.7309224276059625, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.821102876553237, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.0246702670276813, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.15405894754203403, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.02166211367619, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.393628401202249, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9365634973227106, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.67412890635756, enabled: true}
  - id: 240
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9910, 9915, 9919, 9925, 9926, 9934, 9940, 9950, 9959, 9991]
    representative:
      id: 9818
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6349153061488678, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.47100984421566333, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5794150070840058, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9875556976850473, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.1290478371957905, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.008755029435077874, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5481818201557953, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5480233152139372, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.20196079847002746, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.0264966907841373, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -4.863344837129017, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5695800401703774, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7475090310138734, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.11332033208386011, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2763117223826053, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2181979157672881, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4314650199628387, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.1924515392038415, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.7919237751343098, enabled: true}
  - id: 241
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9901, 9903, 9911, 9928, 9931, 9943, 9945, 9963, 9975, 9985, 9987, 9988]
    representative:
      id: 9901
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.1021029186039577, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3365429721688146, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3274634827425156, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9447578863557627, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.1799739582441391, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.46705174136457667, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.8083179351236338, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.4373561605045058, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.6529321398734007, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -4.840999699721321, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.26466859753421756, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6159030327464001, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.174988400626304, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9661227556666458, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
  - id: 242
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9916, 9974, 9994]
    representative:
      id: 9916
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.104721777101908, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.49976110453689887, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.5488541976017474, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.31404323237538473, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.5943267625971345, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.828346670752391, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.530928842353364, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1972110210578517, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9304366957606816, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.15712701955491237, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.1250803101791156, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -4.495492460035996, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.00047966719149794557, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1663957930004203, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.0980927229061832, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.173073663576608, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9784597884882923, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.758058590570298, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.14280278295234639, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.23587034165542026, enabled: true}
  - id: 243
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9948]
    representative:
      id: 9948
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7435176784436832, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5978875157363654, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.5786994765690472, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.08547001781688685, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4672010031624423, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3602359606435361, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.10760968260765313, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.433857567336565, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.08026375317322709, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3852208309445144, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.76112762727304, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.577685668513509, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.8517596288474336, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.24937676895469868, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8706122740822798, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7862231633796342, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6986030111255934, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9365634973227106, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.7338813017477706, enabled: true}
  - id: 244
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9979]
    representative:
      id: 9979
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.11945605095052914, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.7299733145595049, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4176371815700305, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.5943267625971345, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.828346670752391, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.05433298991124488, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5481818201557953, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9304366957606816, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.47637057405192573, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.959160245089925, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -4.020455141181813, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0493579301894578, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.9501408282171706, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.0431862156252505, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.47401393243672374, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9728045397687815, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4314650199628387, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.1924515392038415, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9319633720873073, enabled: true}
champion:
  fitness: 0.11226952566826745
  generation: 13
  genome:
    id: 1378
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5704946237063373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2173315838881521, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0857920760100108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6068164552124361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
history:
  - [0, 1.8114274215610264e-62, 1.8114274215610263e-64, 1.802347527683659e-63, 0, 1, 4, 6, 20, 0]
  - [1, 1.8114274215610264e-62, 1.8114274215610263e-64, 1.802347527683659e-63, 0, 100, 4, 6, 20, 0]
  - [2, 1.8114274215610264e-62, 1.8114274215610263e-64, 1.802347527683659e-63, 0, 200, 6, 6, 20, 0]
  - [3, 1.8114274215610264e-62, 1.8114274215610263e-64, 1.8023475276836588e-63, 0, 317, 6, 6, 20, 0]
  - [4, 1.8114274215610264e-62, 1.8114274215610263e-64, 1.8023475276836588e-63, 0, 417, 8, 6, 20, 0]
  - [5, 1.8114274215610264e-62, 1.8114274215610263e-64, 1.802347527683659e-63, 0, 500, 11, 6, 20, 0]
  - [6, 1.8114274215610264e-62, 1.8114274215610263e-64, 1.802347527683659e-63, 0, 600, 12, 6, 20, 0]
  - [7, 1.5727384304881115e-95, 1.5727384304881114e-97, 1.5648549801904515e-96, 0, 760, 10, 6, 20, 0]
  - [8, 1.5727384304881115e-95, 1.5727384304881125e-97, 1.5648549801904486e-96, 0, 810, 11, 6, 20.01, 0.01]
  - [9, 1.5727384304881115e-95, 1.5727384304881125e-97, 1.564854980190448e-96, 0, 900, 9, 6, 20, 0]
  - [10, 7.457281635742563e-81, 7.45728163574258e-83, 7.41990154252974e-82, 0, 1023, 9, 6, 20, 0]
  - [11, 8.733039646571254e-37, 8.733039646571253e-39, 8.689264736092444e-38, 0, 1124, 8, 6, 20, 0]
  - [12, 8.733039646571254e-37, 8.733039646571253e-39, 8.689264736092444e-38, 0, 1226, 10, 6, 20.02, 0.02]
  - [13, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984538, 0, 1378, 8, 6, 20, 0]
  - [14, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 1400, 2, 6, 20, 0]
  - [15, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 1500, 4, 6, 20, 0]
  - [16, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 1600, 4, 6, 20, 0]
  - [17, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 1700, 6, 6, 20, 0]
  - [18, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 1800, 6, 6, 20, 0]
  - [19, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 1900, 10, 6, 20, 0]
  - [20, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 2000, 6, 6, 20, 0]
  - [21, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 2100, 10, 6, 20, 0]
  - [22, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 2200, 6, 6, 20, 0]
  - [23, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 2300, 10, 6, 20, 0]
  - [24, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 2400, 7, 6, 20.01, 0.01]
  - [25, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 2500, 10, 6, 20, 0]
  - [26, 0.11226952566826745, 0.0013646603988098714, 0.011403371384558212, 0, 2600, 4, 6, 20, 0]
  - [27, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 2700, 4, 6, 20, 0]
  - [28, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 2800, 7, 6, 20, 0]
  - [29, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 2900, 11, 6, 20, 0]
  - [30, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 3000, 4, 6, 20, 0]
  - [31, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 3100, 7, 6, 20, 0]
  - [32, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 3200, 9, 6, 20, 0]
  - [33, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 3300, 9, 6, 20, 0]
  - [34, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 3400, 9, 6, 20, 0]
  - [35, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 3500, 7, 6, 20, 0]
  - [36, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 3600, 10, 6, 20, 0]
  - [37, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 3700, 8, 6, 20.02, 0.02]
  - [38, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 3800, 6, 6, 20.01, 0.01]
  - [39, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 3900, 3, 6, 20.08, 0.09]
  - [40, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 4000, 5, 6, 20.05, 0.08]
  - [41, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 4100, 8, 6, 20.1, 0.09]
  - [42, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 4200, 11, 6, 20.17, 0.12]
  - [43, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 4300, 14, 6, 19.95, 0.07]
  - [44, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 4400, 11, 6, 19.9, 0.07]
  - [45, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 4500, 7, 6, 20.04, 0.05]
  - [46, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 4600, 10, 6, 19.98, 0]
  - [47, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 4700, 10, 6, 20.01, 0.01]
  - [48, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 4800, 7, 6, 20, 0]
  - [49, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 4900, 6, 6, 20.01, 0.01]
  - [50, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 5000, 3, 6, 20, 0]
  - [51, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 5100, 7, 6, 20, 0]
  - [52, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 5200, 6, 6, 20, 0]
  - [53, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 5300, 6, 6, 20, 0]
  - [54, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 5400, 5, 6, 20, 0]
  - [55, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 5500, 5, 6, 20, 0]
  - [56, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 5600, 7, 6, 20, 0]
  - [57, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 5700, 11, 6, 20, 0]
  - [58, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 5800, 7, 6, 20, 0]
  - [59, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 5900, 9, 6, 20, 0]
  - [60, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 6000, 1, 6, 20, 0]
  - [61, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 6100, 7, 6, 20, 0]
  - [62, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 6200, 13, 6, 20, 0]
  - [63, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 6300, 3, 6, 20, 0]
  - [64, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 6400, 8, 6, 20, 0]
  - [65, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 6500, 8, 6, 20, 0]
  - [66, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 6600, 11, 6, 20, 0]
  - [67, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 6700, 10, 6, 20, 0]
  - [68, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 6800, 7, 6, 20, 0]
  - [69, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 6900, 9, 6, 20, 0]
  - [70, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 7000, 7, 6, 20, 0]
  - [71, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 7100, 7, 6, 20, 0]
  - [72, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 7200, 7, 6, 20, 0]
  - [73, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 7300, 10, 6, 20, 0]
  - [74, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 7400, 8, 6, 20, 0]
  - [75, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 7500, 11, 6, 20, 0]
  - [76, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 7600, 6, 6, 20, 0]
  - [77, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 7700, 6, 6, 20, 0]
  - [78, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 7800, 7, 6, 20, 0]
  - [79, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 7900, 8, 6, 20, 0]
  - [80, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 8000, 7, 6, 20, 0]
  - [81, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 8100, 11, 6, 20, 0]
  - [82, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 8200, 9, 6, 20, 0]
  - [83, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 8300, 8, 6, 20, 0]
  - [84, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 8400, 9, 6, 20, 0]
  - [85, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 8500, 8, 6, 20, 0]
  - [86, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 8600, 4, 6, 20, 0]
  - [87, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 8700, 9, 6, 20, 0]
  - [88, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 8800, 9, 6, 20, 0]
  - [89, 0.11226952566826745, 0.002245390513365349, 0.015717733593557437, 0, 8900, 3, 6, 20, 0]
  - [90, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 9000, 5, 6, 20, 0]
  - [91, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 9100, 6, 6, 20, 0]
  - [92, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 9200, 7, 6, 20, 0]
  - [93, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 9300, 3, 6, 20, 0]
  - [94, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 9400, 1, 6, 20, 0]
  - [95, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 9500, 2, 6, 20, 0]
  - [96, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 9600, 5, 6, 20, 0]
  - [97, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 9700, 5, 6, 20, 0]
  - [98, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 9800, 7, 6, 20, 0]
# checksum fnv1a64 4e20ec4072b2d3e6
