taugait_checkpoint: 1
generation: 94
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

rng: 17734093040177820899 5387107302638870084 18116685783756368255 15370689919920321100 8809710515245664753 6292888261065638973 8528014809788293533 7960610008893179491 5645715958032815074 1199554354242354415 9419736739922883927 14696793061559836767 15348128625619924600 1576949468232812320 777474132371687335 1797206736280944809 2322185746414946391 17248505494016985880 9341060516807456528 9155704661762179031 2364047260745026275 12404523286257673242 2619399703497166939 12529580127629870014 8281276956833313829 2423957571375297608 3115417778695560000 10887786015690646376 15040070618253486782 13155712268619678524 15701720807683791101 15452242966731324320 12215183873412180148 9294916321455069061 3274177819968201984 11500467538927976858 2254951556091978542 2894270828253508272 1501259972225181236 2363724985058641460 13220366771841498668 6274825384237688382 13877176286862499869 7238339024012541071 10550247299707141856 13922257855577437813 6132044635156727807 14894566269533360449 7231118357366668722 4295400828873798053 4185224792443697595 2233737329799516224 4947961746030634931 10810337380082439067 14850591509459656919 9321267065093763409 15295365857709106104 4496355631619892403 6772850023773473000 18049293075207805065 5223753913923555997 13900692462431926336 17348789296307785860 3642660939860854787 16026581267099075912 5324252991812789078 1681828329070939833 17228764169193549689 18253756478582075335 13318598131076596718 5788572307372825931 13437205734049633552 15775112801122444779 1225134378897869438 10231280456538796832 1617339399492184191 16429585414496679563 10790949882415665639 15549550019354390667 9675561972297816270 14117727697847890543 2638462523603750073 15104963146856756401 7359038050846868009 7924360979893590069 12868059465753884352 2852660970959854139 6693232879327263765 12921587130437101954 14179202672118630576 5845309557493412165 12816903311003446368 9246465928674967963 14196653820250515337 12328823929053789741 4351242663453151186 5001418847883990638 10220677899803686884 2688811877718458408 9282424272704041849 15749066634194210148 8315249092225222157 3464823623493696345 7860664647033271998 15736817070900277588 5851770467899335299 18428564598856684416 649621085105089050 14399922501340172550 7757278853795511005 17536626998830215960 17109312163227739814 1795919821445825106 11352326441732616770 12405310574838384536 13471492253979735713 13616395678727431308 17145247016637863937 13676093891669471663 7668504037805221090 12992099705172375822 13195768391197379470 12531055156356299126 14553476793053394404 7723388478883616392 2455693704097824284 17200267574057604483 5209960690206286475 17691036234549845124 4826226768848497449 16801900116749000333 14006248751983178550 13963902513468984270 10380446766830372582 11800865136396991064 723229340697370773 11680337157125982074 14444530312460898234 9480350104515257407 10496484508274326380 3922166633209810595 4177421104183306478 4682127153971239452 5123181843405504958 16736777164023049606 15307323375643972620 15995913923776762476 204494339282230164 102432608927972744 15665637847419909536 15004688719339993867 9191293525247601294 18060425622446538392 1547413176003742497 17493071604589971346 12674085430749428534 6195179847277099169 5654298156061783123 556251136499951403 1936835731218644159 1900088687935995046 12224075558541922503 15722584506784196662 12924120695261869758 3647059868762813333 16421133562761240654 5630533596409794784 7723296102545421018 17867285495333447307 4568164605155942764 591297418660255758 15591717104965538705 13306645305056202260 17975644547880556667 10808439996849047109 15163676816630611569 2691576386208371786 870787008692483453 16564941788037683245 15508888066343889552 17603642143503615132 4173305360298658500 15789247847324589973 5511309736371419779 6879193940696574928 2555488760606138466 2295762342759432766 10210120205901077105 11084051060847188905 13320714128711592538 15487571115995888704 7354350397544926376 14284427516423924263 16192176146516654482 12456926409540241487 2724918708837139401 18139696617005125108 11383193371702625511 9317363639718571450 6132335796742283996 6729876988111930772 9986469014549027787 2701444240405831535 14301435226720543798 1496930443059279478 2652371564516019186 14520376135386250979 6183542384235960564 10670905668126480016 8002076120572091242 4365344014727230227 4388818361525388554 12114637656902641924 8585169017872487997 11246248385261663469 11369291715548327587 13323001786980520189 6384182586208750617 8875622322037284867 15602069956508324879 13676649911670345183 1254192018939435259 10503679021826931093 15047183655784392018 5819113748291223402 3619896498203656510 1099581438070900992 17272819083879947610 15767969610823369116 9145375143564874573 50453301100238481 11693302420943880747 9032752109642026706 15753873235908536089 14925958638653894323 15748985791849571773 13546036882587345567 10729318159950484987 2613540783695736605 180709054948216080 104310211539152532 16167706949714278127 16921105589190919501 9653056472679542872 18183175180067826608 13977579489868981123 22075500485511391 17769823046359924644 4573145180472011671 6977355411975073330 11490121739985659546 14808858800611334763 9388975904558736233 8476015554284371262 3919869550303214814 5064292811536819370 15652724867002105850 7097275380110585832 35420581597928616 17576739322923070616 15265540467998218015 3575796894670093487 423121066933650795 12542217740051127220 7159694001079573047 4081470821362661554 17106673257855448962 8346131306918210275 17537456929477260680 11073950298060447905 4692219200213135071 10658679606002603963 10159433997206116993 12196031839228062832 18188141305959681531 11056204153254613420 14114726088582717631 17689126547078671438 12246836887509209192 11095430438476857304 2715637062789160009 10838729708649385351 2547005094772209640 13647967471968694781 17081374117421124575 15006100060320380050 5686855358064839763 13873302813467907972 12620346191684516926 15244651008331474901 9166595077305368585 1446252104124528927 10015682770964246453 100608925425426369 195885685509738902 18178656907197671568 10279099277450694153 15646279391493385546 9851974205757927628 17622740129603211156 11788934461658575788 164159725811669472 10698261034212003071 6214403024324507179 204628871934889778 5111485036550267068 10698389838622253666 1670995291593071813 4385208753671691062 15607990940408885331 1450411222092653552 7428535732171487406 50
next_genome_id: 9500
next_species_id: 16
threshold: 6
innovations:
  next_node: 15
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 7, 10], [1, 8, 12], [2, 5, 2], [2, 6, 7], [2, 10, 16], [3, 5, 3], [3, 6, 8], [3, 11, 18], [3, 13, 22], [4, 5, 4], [4, 6, 9], [4, 12, 20], [4, 14, 24], [7, 6, 11], [8, 5, 13], [9, 5, 15], [10, 6, 17], [11, 6, 19], [12, 5, 21], [13, 5, 23], [14, 6, 25]]
  splits: [[0, 5, 9], [1, 5, 8], [1, 6, 7], [2, 6, 10], [3, 5, 13], [3, 6, 11], [4, 5, 12], [4, 6, 14]]
genomes:
  - id: 9400
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9401
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4021893461155743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9806002694047194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.507732107610079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6025287891963916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.627173938678887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0667074461556796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0473737013072422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9941830917001984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8531251339566046, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9402
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8408850939465263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.07490128857256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18950933280562554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9403
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9601441585336328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8218317000030682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.141541153397179, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1388573437026006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.785387814767151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0081109230218246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19660684724431868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.464949777442079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2595219722797315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9305024066546503, enabled: true}
      - {innovation: 18, source: 3, target: 11, weight: 1.3255876342585629, enabled: true}
      - {innovation: 19, source: 11, target: 6, weight: 0.5904252182704725, enabled: true}
  - id: 9404
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.238182889211564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8120055512420414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.543377172772717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3611481564731513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.073941697415942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19660684724431868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9325075273079817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960852121445695, enabled: true}
  - id: 9405
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30855582516081104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11517644950376052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8092703643722383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.703783185609529, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26393666356571177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.252013078577752, enabled: true}
  - id: 9406
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46397773672398746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.507732107610079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0769951994446443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.088937699925619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.240364213399583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2233193420561241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.145279421723231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3303162039828209, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9407
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7086028615659061, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3368235559888184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.141541153397179, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.483952847753082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8258337070450625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0667074461556796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3596246975667172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06289096296026353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3869810612691269, enabled: true}
  - id: 9408
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40629623679552623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4973500989914281, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10292691397074168, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8092703643722383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0081109230218246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.02696413079739418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4712108412968142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26393666356571177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.252013078577752, enabled: true}
  - id: 9409
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1220992395997789, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6892961736852172, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.507732107610079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0769951994446443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8983045520789994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8180902195360202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3146020290869078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3373128740922278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4734974203886838, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9410
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40629623679552623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0453001529815682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22498904572222722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7400672079660392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5710955976849688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.261490539994136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26393666356571177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6913482929577293, enabled: true}
  - id: 9411
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6219939383572877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5075843277656067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11305177381535941, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3953758406132626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.883301272288302, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9412
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4777086217182074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14182965071727544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9635806487208574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19660684724431868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.464949777442079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24448662989150183, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9413
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30855582516081104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0453001529815682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3476834738912125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0667074461556796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19660684724431868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1504549453246578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06289096296026353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6398653155097778, enabled: true}
  - id: 9414
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6980082785458119, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2615689410233668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0081109230218246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19660684724431868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.706232904911721, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9415
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40629623679552623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8218317000030682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19557860850693332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3514557319559353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0667074461556796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3596246975667172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10237453208751252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4092449063069044, enabled: true}
  - id: 9416
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0900837016241396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0135578872583846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4564086603957682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2956063741557775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9822774750972507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.378933069349622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07782280372475303, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9325075273079817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11436151427127061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.538917522071159, enabled: true}
  - id: 9417
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0610353418597198, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3953758406132626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.059046802307069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08924044135577269, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.998235520888884, enabled: true}
  - id: 9418
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3650231911876548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0135578872583846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.104582496703322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.680743598498226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.378933069349622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3596246975667172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.12912430639731, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27708326096316094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6427537452521979, enabled: true}
  - id: 9419
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5453336707146352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2618886231005328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9109907389076094, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8951848385125829, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3953758406132626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.059046802307069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3146020290869078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8864979996581368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9420
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46397773672398746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44522880784276136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48791365870826064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.579084419761144, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.073941697415942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.200333818715345, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8864979996581368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4569608193533204, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960852121445695, enabled: true}
  - id: 9421
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9813152228152522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.251773263631537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2924447688922225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9851580474297148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.340085671688919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21043677757471435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9422
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9601441585336328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.847064100034627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.141541153397179, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3507417329778961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.785387814767151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0081109230218246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19660684724431868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9325075273079817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2595219722797315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9423
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.013045421235601, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.695075331987847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783228382094444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.543377172772717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.305596247913674, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6617734921789464, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.222017123323552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35416979466998477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9424
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46397773672398746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.344803117109843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0769951994446443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.627173938678887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8180902195360202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.513894702715102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3373128740922278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9425
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9598036294224899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8092703643722383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9851580474297148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26393666356571177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.252013078577752, enabled: true}
  - id: 9426
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40629623679552623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44473157687962384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6996950769378611, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8092703643722383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0896068630429627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2011824517554683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3203992510506568, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0852908685676546, enabled: true}
  - id: 9427
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30855582516081104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9035674096841673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9239395360992826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16500974060442852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9636473412732832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0081109230218246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28708177431457926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.464949777442079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8294950352538855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5637825615038452, enabled: true}
  - id: 9428
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.017231267217818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0453001529815682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4564086603957682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6029991882071875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9849117322205512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0061874069377421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.941888491020336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8254429565126471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.538917522071159, enabled: true}
  - id: 9429
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3650231911876548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.141541153397179, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0583071202916337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3514557319559353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0667074461556796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28471843712700895, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1001815640368204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9430
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3367808857539347, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7438294328623654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6674323533613757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6515525000007918, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9207695164905643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.517989658246259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16741342688660985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8864979996581368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.068838328545692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5323386237928346, enabled: true}
  - id: 9431
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5427641560634173, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5107290064884402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.563986463193438, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9533253465688345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48164739492161224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0523767968257154, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06887099209848958, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7937545264059906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11436151427127061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9432
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0900837016241396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0453001529815682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4564086603957682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3953758406132626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.059046802307069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9707445556877314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.941888491020336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9433
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7514603699760034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.30122802498572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.563986463193438, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0667074461556796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06887099209848958, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7309156489009008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06289096296026353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.252013078577752, enabled: true}
  - id: 9434
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7514603699760034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.769387468426165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.563986463193438, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1752251999241063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.627173938678887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0667074461556796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6057245354421041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3373128740922278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06289096296026353, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9435
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.003471523912565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.695075331987847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783228382094444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3930625005898163, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6519937040701012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9325075273079817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5184433507179635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9436
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8467297794366344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6524219542242439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0583071202916337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5931389644355187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8488761306107012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2318750257594933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45020909463339664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9437
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29005372781464966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7814635845589452, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40132551013649875, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -0.33673863601812193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0585048872996525, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9438
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8662448003329166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8218317000030682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5779094421399853, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1388573437026006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.785387814767151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.378933069349622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19693007613709168, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.464949777442079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11436151427127061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9439
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8796232298524345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0135578872583846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.104582496703322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40132551013649875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11436151427127061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9440
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.182519230454912, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.029033652434398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9813152228152522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.543377172772717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5275624729546586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0081109230218246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19660684724431868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.889413784348648, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11436151427127061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9441
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8467297794366344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01742423198233156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0583071202916337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.878862097580784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.094060100974733, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8488761306107012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2318750257594933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47630473213722846, enabled: true}
  - id: 9442
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.003471523912565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0445025714134024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783228382094444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4697143382720289, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4071707172732992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3923768783161766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.743115194076147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9443
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8467297794366344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.884342691292725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8327209886575357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3875269010661921, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36090912135398656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.094060100974733, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9354597809899742, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5240265118208933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11436151427127061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9444
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6455247563175335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3941374332370622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6515525000007918, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.327908536914984, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.383496120300574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.268037936942663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.068838328545692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5323386237928346, enabled: true}
  - id: 9445
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5922118118096369, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8218317000030682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7719150167186963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.483952847753082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3514557319559353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.073941697415942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3596246975667172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8394235255573259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.061513701752736405, enabled: true}
  - id: 9446
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.588111572426888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.063525836534916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.252013078577752, enabled: true}
  - id: 9447
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40629623679552623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8092703643722383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8180902195360202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16250470962834562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26393666356571177, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.635179458189381, enabled: true}
  - id: 9448
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45829376989664217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2039171584926059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0583071202916337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8100736517331628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7677257853305761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8488761306107012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2318750257594933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5323386237928346, enabled: true}
  - id: 9449
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3650231911876548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8218317000030682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4634702081912797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1388573437026006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8413873194311249, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9892876066302158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5296150315204026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1831844705186727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6427537452521979, enabled: true}
  - id: 9450
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8467297794366344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.719540170102015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9813152228152522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0583071202916337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8983045520789994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.955754516794171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5420384237176816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.35813395702203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9451
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5397318401242781, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8759149588980426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6524219542242439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8447921743087818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4110860861121572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.094060100974733, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8488761306107012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8864979996581368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2960302290359573, enabled: true}
  - id: 9452
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5453336707146352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2618886231005328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0251999081179217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5197601645177323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3953758406132626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.059046802307069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3146020290869078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8864979996581368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0988688367474226, enabled: true}
  - id: 9453
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0453296090606623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9989761367094557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1388573437026006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.900735082618406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5296150315204026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7470843170054675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9971372896306473, enabled: true}
  - id: 9454
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9540136763947764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28298451529192303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.791045322127177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19660684724431868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4362137076776917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4196218011232749, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960852121445695, enabled: true}
  - id: 9455
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0900837016241396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48534124424914193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4564086603957682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28298451529192303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.030598092090538764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.073941697415942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9707445556877314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.941888491020336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14599844300257447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960852121445695, enabled: true}
  - id: 9456
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6219939383572877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40132551013649875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8100736517331628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.603323116820229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8864979996581368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08704705591966344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5323386237928346, enabled: true}
  - id: 9457
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7575681418581492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.289267475288271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.073941697415942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.950741916308269, enabled: true}
  - id: 9458
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0453296090606623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6367560475843055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8931344066761849, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6350781415452358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.900735082618406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.137383694909179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7470843170054675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36761116200007193, enabled: true}
  - id: 9459
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8298233165974793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0135578872583846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9813152228152522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.543377172772717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0759592159239588, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.774041320376158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9634161250166633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1472448581437638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11436151427127061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9028489584145593, enabled: true}
  - id: 9460
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4777086217182074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16500974060442852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.487969368244297, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9007059615044798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9461
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46397773672398746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0135578872583846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.507732107610079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0769951994446443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.627173938678887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.378933069349622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9397751643106103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9325075273079817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11436151427127061, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9462
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.004060875036662637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0135578872583846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.104582496703322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3875269010661921, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.378933069349622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.009996699471536585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6192365804358348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11436151427127061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9463
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.518348348166245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9849117322205512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9963078626242399, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8392233243770413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9464
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13789226523304488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.148548364290795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8100736517331628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.603323116820229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5227330052728313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.738965186697917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3117191287568449, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1806857559020925, enabled: true}
  - id: 9465
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46397773672398746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0135578872583846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9813152228152522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0769951994446443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8180902195360202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005564811977811224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3373128740922278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.201652796881753, enabled: true}
  - id: 9466
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30855582516081104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4242268623933991, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23904686557655616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31683690053065755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5275624729546586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0667074461556796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3596246975667172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1530175061407115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5448828082385084, enabled: true}
  - id: 9467
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46397773672398746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49446963292975094, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.507732107610079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0769951994446443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.627173938678887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8180902195360202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3146020290869078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3373128740922278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9468
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1649692671717693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8596735654162666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0251999081179217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3451852675780874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3953758406132626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.059046802307069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3146020290869078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6899739337123887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5323386237928346, enabled: true}
  - id: 9469
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.204442608433874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.53186759555842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30974820372012524, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9482670080982778, enabled: true}
  - id: 9470
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.533303577329649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7248076847678051, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0251999081179217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3953758406132626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.059046802307069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3146020290869078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8864979996581368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9471
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0453296090606623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6524219542242439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1388573437026006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8983045520789994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26200716045521566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5296150315204026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7470843170054675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
      - {innovation: 18, source: 3, target: 11, weight: 1.3448806244073566, enabled: true}
      - {innovation: 19, source: 11, target: 6, weight: 0.5904252182704725, enabled: true}
  - id: 9472
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3243003558092465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9851580474297148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5485353014724308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9473
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5427641560634173, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7081282960035458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.104582496703322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.543377172772717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.378933069349622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6617734921789464, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9325075273079817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11436151427127061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9474
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.289267475288271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6813499186115104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6073879758650593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.032512937376808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.411553540461948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960852121445695, enabled: true}
  - id: 9475
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30855582516081104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.695075331987847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23904686557655616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5519742485454189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.963290736141476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.738796352897853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19660684724431868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.933270345073969, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3173239554226586, enabled: true}
  - id: 9476
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30855582516081104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4242268623933991, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23904686557655616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.167248812296791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5275624729546586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4062115094895535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19660684724431868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6991001374528778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8294950352538855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.711711095904484, enabled: true}
  - id: 9477
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06443278415878279, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8759149588980426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0952396819553147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6515525000007918, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.443344308933574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0081109230218246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3684937618996449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.068838328545692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5637825615038452, enabled: true}
  - id: 9478
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0900837016241396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0453001529815682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4564086603957682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6170435151684237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.059046802307069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9707445556877314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.941888491020336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1325019916580974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.538917522071159, enabled: true}
  - id: 9479
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8465885395174096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6524219542242439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0583071202916337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8983045520789994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.623870184765272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8488761306107012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2318750257594933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9480
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8218317000030682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.141541153397179, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3514557319559353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3596246975667172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06289096296026353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6427537452521979, enabled: true}
  - id: 9481
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30855582516081104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4777086217182074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3035353678094208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08931837924262043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7820144272235234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0081109230218246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19660684724431868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.464949777442079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8294950352538855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5637825615038452, enabled: true}
  - id: 9482
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0453296090606623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8218317000030682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4634702081912797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1388573437026006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8413873194311249, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.900735082618406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5296150315204026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7470843170054675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9189687839103333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9971372896306473, enabled: true}
      - {innovation: 18, source: 3, target: 11, weight: 1.3448806244073566, enabled: true}
      - {innovation: 19, source: 11, target: 6, weight: 0.5904252182704725, enabled: true}
  - id: 9483
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.810020757526952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1134694977262112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.229840060705322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13392858099496058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.020868410151875, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.059046802307069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.128542160302174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8864979996581368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25284287722649235, enabled: true}
      - {innovation: 18, source: 3, target: 11, weight: 1.3448806244073566, enabled: true}
      - {innovation: 19, source: 11, target: 6, weight: -0.35485960228790137, enabled: true}
  - id: 9484
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0135578872583846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9813152228152522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19036426696362607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2685526758738105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.340085671688919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8567488665727663, enabled: true}
  - id: 9485
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5397318401242781, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8759149588980426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.104582496703322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1056096332545102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.378933069349622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1402834470312205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9325075273079817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.068838328545692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9486
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.746258620253256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9849117322205512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9851580474297148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0987422797333584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8923204387403552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9487
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.267831352326819, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3974934953461147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6524219542242439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0583071202916337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.030598092090538764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.059046802307069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5818033612447312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.941888491020336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.538917522071159, enabled: true}
  - id: 9488
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5453336707146352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.473593848418529, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1168352369731889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1388573437026006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2100723310676997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.059046802307069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19660684724431868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8864979996581368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2595219722797315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1307501442378534, enabled: true}
  - id: 9489
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4383383491412966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8218317000030682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9303648650871273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3514557319559353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.030989643553345214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3596246975667172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9490
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8467297794366344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0135578872583846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9813152228152522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.543377172772717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2048493779468163, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5420384237176816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2318750257594933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7800558792636373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9491
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6037561597008565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8218317000030682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9714765431343165, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21040741447905664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.900735082618406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7808215149228176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48047096291131064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5455466447938664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9971372896306473, enabled: true}
  - id: 9492
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.201088804258073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29005372781464966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0251999081179217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17767879764304673, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: -0.3953758406132626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.059046802307069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7584814415163188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3787597266606036, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.3006639395387508, enabled: true}
  - id: 9493
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9434628152518973, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8861575298799464, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40132551013649875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4866755183696523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08704705591966344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9494
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5397318401242781, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5400866100551549, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4564086603957682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6515525000007918, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8100736517331628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.059046802307069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9707445556877314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.941888491020336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14967335589193254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2047324713941159, enabled: true}
  - id: 9495
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8801299257384958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0453001529815682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6524219542242439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4917416427726897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.602211444286203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8488761306107012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.115385073172745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 9496
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7361327798299954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.289267475288271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.586378582235574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2924447688922225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18722820472499213, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8864979996581368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11436151427127061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9616634649048086, enabled: true}
  - id: 9497
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0453296090606623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8218317000030682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4634702081912797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1388573437026006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5223311003554576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.900735082618406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5296150315204026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.98767794335683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.564020746064532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9971372896306473, enabled: true}
      - {innovation: 18, source: 3, target: 11, weight: 1.3448806244073566, enabled: true}
      - {innovation: 19, source: 11, target: 6, weight: 0.5904252182704725, enabled: true}
  - id: 9498
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8467297794366344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.289267475288271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37569581103801064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19660684724431868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8864979996581368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08704705591966344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1067868486392674, enabled: true}
  - id: 9499
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8467297794366344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.289267475288271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28298451529192303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3237717883674647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.223605100658377, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6012819879644922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8864979996581368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2652494965780363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960852121445695, enabled: true}
species:
  - id: 0
    best_fitness: 3.508175573600449
    last_improved: 62
    created: 0
    members: [9400, 9401, 9402, 9403, 9404, 9405, 9406, 9407, 9408, 9409, 9410, 9411, 9412, 9413, 9414, 9415, 9416, 9417, 9418, 9419, 9420, 9421, 9422, 9423, 9424, 9425, 9426, 9427, 9428, 9429, 9430, 9431, 9432, 9433, 9434, 9435, 9436, 9437, 9438, 9439, 9440, 9441, 9442, 9443, 9444, 9445, 9446, 9447, 9448, 9449, 9450, 9451, 9452, 9453, 9454, 9455, 9456, 9457, 9458, 9459, 9460, 9461, 9462, 9463, 9464, 9465, 9466, 9467, 9468, 9469, 9470, 9471, 9472, 9473, 9474, 9475, 9476, 9477, 9478, 9479, 9480, 9481, 9482, 9483, 9484, 9485, 9486, 9487, 9488, 9489, 9490, 9491, 9492, 9493, 9494, 9495, 9496, 9497, 9498, 9499]
    representative:
      id: 9313
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.180384969777716, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1947718559937224, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.1790474316262861, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.858106332583986, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.068838328545692, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0058478618138513, enabled: true}
champion:
  fitness: 3.508175573600449
  generation: 62
  genome:
    id: 6274
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
history:
  - [0, 3.0477401937058114e-67, 3.0477401937058116e-69, 3.03246320430217e-68, 0, 29, 1, 6, 10, 0]
  - [1, 9.082650195047267e-36, 9.082650195047267e-38, 9.037122839706007e-37, 0, 165, 1, 6, 10, 0]
  - [2, 9.082650195047267e-36, 9.082650195047267e-38, 9.037122839705978e-37, 0, 200, 1, 6, 10, 0]
  - [3, 9.082650195047267e-36, 9.082650195047267e-38, 9.037122839705978e-37, 0, 300, 1, 6, 10, 0]
  - [4, 9.082650195047267e-36, 9.082650195047267e-38, 9.037122839705978e-37, 0, 400, 1, 6, 10, 0]
  - [5, 9.082650195047267e-36, 9.082650195047267e-38, 9.037122839705978e-37, 0, 500, 1, 6, 10, 0]
  - [6, 9.082650195047267e-36, 9.092860563508368e-38, 9.037025931408065e-37, 0, 600, 1, 6, 10, 0]
  - [7, 9.082650195047267e-36, 9.082650195047267e-38, 9.037122839705978e-37, 0, 700, 1, 6, 10.01, 0.01]
  - [8, 5.531715509049604e-05, 5.531715516265813e-07, 5.503987437079679e-06, 0, 880, 1, 6, 10, 0]
  - [9, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 900, 1, 6, 10, 0]
  - [10, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1000, 1, 6, 10, 0]
  - [11, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1100, 1, 6, 10, 0]
  - [12, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1200, 1, 6, 10, 0]
  - [13, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1300, 1, 6, 10, 0]
  - [14, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1400, 1, 6, 10, 0]
  - [15, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1500, 1, 6, 10, 0]
  - [16, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1600, 1, 6, 10, 0]
  - [17, 5.531715509049604e-05, 1.106343101809921e-06, 7.744401712669445e-06, 0, 1700, 1, 6, 10, 0]
  - [18, 5.531715509049604e-05, 1.106343101809921e-06, 7.744401712669445e-06, 0, 1800, 2, 6, 10, 0]
  - [19, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1900, 1, 6, 10.01, 0.01]
  - [20, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 2000, 1, 6, 10.03, 0.05]
  - [21, 5.531715509049604e-05, 5.531715509049798e-07, 5.503987437152203e-06, 0, 2100, 1, 6, 9.91, 0.02]
  - [22, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 2200, 2, 6, 9.86, 0]
  - [23, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 2300, 1, 6, 9.68, 0.01]
  - [24, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 2400, 1, 6, 9.76, 0]
  - [25, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 2500, 1, 6, 9.67, 0]
  - [26, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 2600, 2, 6, 9.61, 0]
  - [27, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 2700, 3, 6, 9.81, 0]
  - [28, 5.531715509049604e-05, 5.531716794386829e-07, 5.503987424234218e-06, 0, 2800, 1, 6, 9.73, 0]
  - [29, 5.531715509049604e-05, 5.534865335857162e-07, 5.503956672395593e-06, 0, 2900, 1, 6, 9.8, 0]
  - [30, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3000, 2, 6, 9.67, 0]
  - [31, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3100, 1, 6, 9.57, 0]
  - [32, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3200, 1, 6, 9.57, 0]
  - [33, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3300, 1, 6, 9.58, 0]
  - [34, 5.531715509049604e-05, 1.106343101809921e-06, 7.744401712669445e-06, 0, 3400, 2, 6, 9.69, 0]
  - [35, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3500, 1, 6, 9.61, 0]
  - [36, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3600, 2, 6, 9.45, 0]
  - [37, 5.531715509049604e-05, 5.531715509526135e-07, 5.5039874371474e-06, 0, 3700, 3, 6, 9.33, 0]
  - [38, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3800, 2, 6, 9.35, 0]
  - [39, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3900, 1, 6, 9.38, 0]
  - [40, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4000, 1, 6, 9.38, 0]
  - [41, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4100, 1, 6, 9.37, 0]
  - [42, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4200, 2, 6, 9.36, 0]
  - [43, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4300, 3, 6, 9.35, 0]
  - [44, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4400, 1, 6, 9.44, 0]
  - [45, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4500, 1, 6, 9.31, 0]
  - [46, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4600, 1, 6, 9.4, 0]
  - [47, 5.531715509049604e-05, 5.531715509049649e-07, 5.503987437152206e-06, 0, 4700, 1, 6, 9.39, 0]
  - [48, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4800, 1, 6, 9.52, 0.01]
  - [49, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4900, 1, 6, 9.51, 0]
  - [50, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5000, 1, 6, 9.52, 0]
  - [51, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5100, 2, 6, 9.53, 0]
  - [52, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5200, 1, 6, 9.44, 0]
  - [53, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5300, 1, 6, 9.52, 0]
  - [54, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5400, 1, 6, 9.45, 0]
  - [55, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5500, 1, 6, 9.47, 0]
  - [56, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5600, 2, 6, 9.49, 0]
  - [57, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5700, 3, 6, 9.5, 0]
  - [58, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5800, 4, 6, 9.37, 0]
  - [59, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5900, 2, 6, 9.31, 0]
  - [60, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 6000, 3, 6, 9.49, 0]
  - [61, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 6100, 1, 6, 9.54, 0.01]
  - [62, 3.508175573600449, 0.03508230890755539, 0.34905900673723217, 0, 6274, 1, 6, 9.65, 0]
  - [63, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 6300, 1, 6, 9.79, 0]
  - [64, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 6400, 1, 6, 10, 0]
  - [65, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 6500, 1, 6, 10, 0]
  - [66, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 6600, 1, 6, 10, 0]
  - [67, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 6700, 1, 6, 10, 0]
  - [68, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 6800, 1, 6, 10, 0]
  - [69, 3.508175573600449, 0.07016351147200899, 0.4911445803040621, 0, 6900, 1, 6, 10, 0]
  - [70, 3.508175573600449, 0.06873170859694014, 0.4812284733260619, 0, 7000, 1, 6, 10, 0]
  - [71, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 7100, 1, 6, 10, 0]
  - [72, 3.508175573600449, 0.03508175573604869, 0.34905906228967165, 0, 7200, 1, 6, 10, 0]
  - [73, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 7300, 1, 6, 10, 0]
  - [74, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 7400, 1, 6, 10, 0]
  - [75, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 7500, 1, 6, 10, 0]
  - [76, 3.508175573600449, 0.035081756498190876, 0.3490590622130723, 0, 7600, 1, 6, 10, 0]
  - [77, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 7700, 1, 6, 10.01, 0.01]
  - [78, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 7800, 1, 6, 10, 0]
  - [79, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 7900, 1, 6, 10.01, 0.01]
  - [80, 3.508175573600449, 0.03568738508250046, 0.3490502081199424, 0, 8000, 1, 6, 10, 0]
  - [81, 3.508175573600449, 0.03508175573600451, 0.3490590622896755, 0, 8100, 1, 6, 10, 0]
  - [82, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 8200, 1, 6, 10, 0]
  - [83, 3.508175573600449, 0.03508175573613302, 0.3490590622896623, 0, 8300, 1, 6, 10, 0]
  - [84, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 8400, 1, 6, 10, 0]
  - [85, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 8500, 1, 6, 10, 0]
  - [86, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 8600, 1, 6, 10, 0]
  - [87, 3.508175573600449, 0.03508175573634094, 0.3490590622896409, 0, 8700, 1, 6, 10, 0]
  - [88, 3.508175573600449, 0.035516915623453514, 0.34904218035852047, 0, 8800, 1, 6, 10.01, 0.01]
  - [89, 3.508175573600449, 0.035081765498354636, 0.34905906130853664, 0, 8900, 1, 6, 10.01, 0.01]
  - [90, 3.508175573600449, 0.03508175573604869, 0.34905906228967165, 0, 9000, 1, 6, 10.02, 0.05]
  - [91, 3.508175573600449, 0.03508682732654704, 0.34905855622277643, 0, 9100, 1, 6, 10.03, 0.07]
  - [92, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 9200, 1, 6, 10.06, 0.1]
  - [93, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 9300, 1, 6, 10.04, 0.15]
# checksum fnv1a64 a833aee27fcd9877
