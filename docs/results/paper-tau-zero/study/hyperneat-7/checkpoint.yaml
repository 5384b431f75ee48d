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

rng: 16127027757445527726 17333441008323376039 11005626550113275642 16638319321184989706 12901395269517152231 2325734452634149432 8602134386079564429 730659829994586721 13715850404813676176 13388883839238384336 2092545447532286602 15656054478824363169 6782482357379666295 18290802457699671854 12733979753681256648 13910560451595616102 2481317146527548615 16454182888278733166 4692547004956955310 9003202202922713246 15898050047040757086 5342498687186264224 8077836259924812387 884766532524402814 9064671384078836724 9111015921949674650 4071836311397575068 3666121968577024220 3014181585887252945 4802123742576019444 5709003316336334101 17458190065919659214 10247781294777587746 16351570354308212889 16229239063266763125 10880981497947376618 1057203523724522353 8797815327605926136 1511396571110342230 12166642754099892795 16015323338196753569 13397015382427069000 12172406954071638368 16327564457805245045 14443917480358821739 14606501802198854239 10017180921458584445 5865385719663590764 8924208020343851802 17375962935105775598 6351184802121032321 14184106351814758073 1688933242452952899 5209380569445062143 4136372146505001768 15887857498988977325 6595766917372952989 1790628245135786386 3853204008969986801 2830547660573857618 7568087586158351851 9703982148409595320 14566746491232633536 2515258678879838686 13245365470882450163 5580939953490383038 5718224839259617695 5528451779398499407 12415732818760600443 6127000789283950460 12869969384477584133 13059515489150453136 14831317332132852875 5605651375263085220 8105583023533249638 7079247197174002550 12632807610605159842 15947030325866267839 12793856284730993370 7164359768855479390 14778707911101942238 13235684814360779006 18204042663218919501 4982423339190046900 1955396628012239265 4618076111621036525 7113524222307065372 17098519687973332414 13498815556885581426 14446294800881802782 2136708571001288530 12326297762710677533 10673251916404922307 9123243743471906727 9534739696332998442 14857373181735189567 11005288634944202859 6837569284520702998 11611473069915594738 16758717691666602630 15117101532108410751 8345923761963628955 3313644969369012086 17873169464327392355 16868351559527570046 16413572060742628500 12097461873104713904 14732306915500677247 11183039915291468590 2211044046180955050 1171695635205212842 17115175431595885355 2589629649804720458 6152418610732592649 7160879396385608557 12917026827690548424 6957035203432027951 1156091782023776779 9329574411342525383 17903795815225219634 14736608081577974446 11734758579600623497 11888172426334762154 7381396801665965679 18435124688818911230 13683630533678084625 5749680720429906328 12021985140162737842 361582449900152218 16052535569151462457 5456437012279908156 8303866825903788874 12708828414829016488 8068335523196776783 4691791716517942431 14566240504868915445 9231534747794274271 7383046112795308200 11956511483874958214 16583317742532279242 15829029330472729245 6726356138094614769 3763662533203462395 7680971382199152599 12897519439354956575 2465789816941695011 10142655470426476564 4459918595091061955 3916676045620406331 8594634020603555054 13222902650153820576 10811903420941825896 6438578014609446471 18369390214670944590 12634925042737981519 16693208910627019875 91105580295855602 11207643549606568988 9028585608276584546 3388331274763475348 12879887178448200639 7771255346502294394 6301210729963287305 17958758737676741274 17154702348310354769 15465321176486398105 4358745967475320916 3795286056064124129 177961962568709249 4334578023020689800 6003579195168157939 701886115763016734 17865581612258691941 9800276455925090120 17006087536073250676 17830838762399911294 8511041266158805524 12498498571500367270 5864383727759533223 4221100027158179990 12735684868275379962 7273671054688964138 8837903012360457387 15274444674330393564 4079412359685512319 1735695289258427328 15229139257363219485 9209986351080580808 8182249758411186437 15115277004228247011 1108449216944411723 7730909188358168183 6500731077087753285 11273317690210491164 4822396760716980192 10882457076873355159 13218939520849066806 3071074416887772825 3446988033512252556 13770077170216674945 15983712967219494748 7135404816684958784 4826840506436289723 10501709750930507606 586646910264762903 7319909747236868379 12131746936872599707 13934737047518881929 16216884569123474662 12574183273100316057 9568580996516130250 9668034565273430189 8503348890420517206 14906705976439880747 14873466546732217463 12565068658760793772 883493256729145517 2682164976240744101 9281047258831368850 11747229757119600526 1309942970861598528 8856799215755106211 5127010424197851903 13052607467819762750 11206203310312513234 11420683268613965520 11225484891495010106 9419503803696120946 13175427507753599016 8887786609637193839 5935339626909807211 7838681419910953054 17772043871335459254 10647291241054618792 17561595744413121967 5970223605989850517 3308870635515420073 13546893664480824928 16552202032693279775 2579649822819784646 223827168113192207 10385518562659600641 16791315763685058287 13167300295653590541 13890566831418868567 6970182137675241520 10249781325329169501 8115733382644935980 10387861872040534869 8611754052486388399 9028156136933849169 16103128591732262609 16600198894110246980 10078779955294481012 13334029472131662614 8028524767157946533 4141622149209879853 14141380266767590730 11700337353739677659 15866130388851020556 10585290287080119002 372211012372706272 8615146367372161550 1796303133144869563 8526348582663100908 10212286701825821735 1039874461949841534 7595095169269053036 522526899284662976 7655867105721827348 5318190118766754500 8374410621322526610 3234900735893087148 13118516209228658710 10250774454468417451 17223262101156561677 7907675805553657446 15384143510033340765 12148145449701504937 3244854243286297194 8154275570275639711 2333850769273707348 2792723316462530615 6355579092615845692 8849968127025962813 11266672056672103213 4438047086319331833 14936705638393857672 6196914955674716772 187887067648042021 4586184998216855275 16306470818928178354 14869554571563478809 266038895084437450 14337314630017693993 13773440889095436190 10365927087106279248 11092512536979358284 9906659319684488933 6311118445837355061 14168461122233706140 10513876811926487152 16628187467800554547 597588640908872140 5180714790987202678 11107359702011030601 4433906890608786257 7187496696586451407 16408253388222602791 4182877612757703907 15309585667659348378 17037332666753269812 212
next_genome_id: 10100
next_species_id: 40
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 7, 10], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [3, 8, 12], [3, 10, 16], [4, 5, 4], [4, 6, 9], [4, 11, 18], [7, 6, 11], [8, 5, 13], [9, 6, 15], [10, 6, 17], [11, 5, 19]]
  splits: [[0, 6, 9], [1, 6, 7], [3, 5, 8], [3, 6, 10], [4, 5, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6136267759164489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4332480153125014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3370443342045891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.105380510453248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6241138889125919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8965895489647709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11259242969714421, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1483349907584468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4332480153125014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3370443342045891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6079647562567514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04505314542603456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6255959796669489, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11259242969714421, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.509580232877406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4983963139749752, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.466645865226257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8470796477280187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6079647562567514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.007207410650768908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2344837071917627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2045360274356811, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21890564841540877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35515267982076215, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2603946487242441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0618999268194969, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9543791759217444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5023583176541426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24746714789552815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5421367992738793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1945414220058863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21890564841540877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35515267982076215, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6136267759164489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3370443342045891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0826769868853656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46667472907008584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1489253123807046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1912539325257572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22360892397568383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11259242969714421, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7340620245413934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1423217094809077, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.718132939467977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0826769868853656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46667472907008584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2344837071917627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1912539325257572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2589238238741679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5906121783060239, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7769644807628768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6136267759164489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4332480153125014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.004085023382578323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6529169594216673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6241138889125919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07781473377673254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11259242969714421, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8189442268649383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6136267759164489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4332480153125014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3370443342045891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.334319481057629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5953597992978474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9871162044557817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3747894974564947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11259242969714421, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8207687079901707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.895216489070201, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1914426984428086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0826769868853656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46667472907008584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1489253123807046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.152127781503028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2589238238741679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11259242969714421, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1670446081168517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6136267759164489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4332480153125014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3370443342045891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.559617352821366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35326345205118226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.001757207227235269, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11259242969714421, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.477598310086083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8279332230469911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9723390332858126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.519199288576276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.516184189226841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8652979986518631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5109064265786178, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25891224556361736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35515267982076215, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6136267759164489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3370443342045891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0826769868853656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46667472907008584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1912539325257572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.001757207227235269, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7668157982236956, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.527945166556696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5041356709160271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6529169594216673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8652979986518631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04505314542603456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25891224556361736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11259242969714421, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.262575215761056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4334843539097797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4519588279371236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3370443342045891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.105380510453248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23022166511665776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2344837071917627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04505314542603456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.001757207227235269, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2039726931859993, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.765798649271201, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.773747734671706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4332480153125014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08044208265263963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.356878643802807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40251953083067826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1489253123807046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36146997239002554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34980020128167144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11259242969714421, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.897936899917497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4332480153125014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3370443342045891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.016392100496637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9427208205624102, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6305126641136107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8965895489647709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2367314836020883, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.580636261640002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48818791543317713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4332480153125014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4607227636739249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5344926565904844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.007207410650768908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13060920596430875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.001757207227235269, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11259242969714421, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8279864800740367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3370443342045891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0826769868853656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9280764931657859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1815502152834765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2589238238741679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7216263013173361, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0276463986147504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6136267759164489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4332480153125014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5846047411825228, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7365934071842686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1945414220058863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8788590611201323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35515267982076215, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.184752535947122, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.527945166556696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7640436248830023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3370443342045891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.977550381871214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.516184189226841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8652979986518631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04505314542603456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25891224556361736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49601212611048284, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8279864800740367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0996904838454724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.004085023382578323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0826769868853656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9306412863391693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1912539325257572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04519090066249065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1993736539836686, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2603946487242441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8279864800740367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.207933662631012, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.161886384851302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3802323560801906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.640875213838211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1306617704603228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21890564841540877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35515267982076215, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2603946487242441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3475814327725057, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.045392557116183424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6529169594216673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.639120424026856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4665835726701086, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1945414220058863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21890564841540877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9286043653498444, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4178394683898583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7049500635835848, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.004085023382578323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6529169594216673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0846502223582455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.144898732011969, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6578041322036086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11259242969714421, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1974874036347516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48818791543317713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8470796477280187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6079647562567514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27826192362417357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8652979986518631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41799705929029896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6758437666338504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35515267982076215, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8680178630279217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6136267759164489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8470796477280187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3156394680621815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.007207410650768908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6241138889125919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1475035521367501, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5437170445014005, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2382455799444085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20651800455172425, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02468659386300398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.105380510453248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34320245562881335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6241138889125919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.001757207227235269, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11259242969714421, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.797761369778563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8279864800740367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.207933662631012, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.161886384851302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3802323560801906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.640875213838211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1945414220058863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21890564841540877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35515267982076215, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8279864800740367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4332480153125014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3370443342045891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.016392100496637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3620671163149582, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.649793146623631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2589238238741679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5906121783060239, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5844485537396906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.253172964353359, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3370443342045891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.105380510453248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0925810180445386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6241138889125919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2848462843276809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11259242969714421, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4871894488596773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4332480153125014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3370443342045891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.105380510453248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1814113865572937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6241138889125919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8965895489647709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31750108297594365, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6136267759164489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22524637493089822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9723390332858126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.016392100496637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.516184189226841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8652979986518631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6305126641136107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8965895489647709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11259242969714421, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.527945166556696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4332480153125014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43753152810671125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8040278897347006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8652979986518631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04505314542603456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25891224556361736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4012665243579323, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6136267759164489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11405188122119891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3370443342045891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8188212634006917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.516184189226841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6050854993719634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6241138889125919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8965895489647709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35515267982076215, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.028417720800108848, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19203656625918036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8470796477280187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4697873460847801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9106690842858912, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04505314542603456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7327603432305205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5437170445014005, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.181996507722428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6136267759164489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2906465818654778, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3370443342045891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.105380510453248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6241138889125919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48442422268808016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0017402190051041266, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22138974289934427, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.527945166556696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1914426984428086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2442964967874772, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46667472907008584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7663420842895569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2020790490225735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13006377391011048, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5906121783060239, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.39169488824994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6136267759164489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9723390332858126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.104479764996638, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.516184189226841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.273341133463714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.098830315935307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25891224556361736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11259242969714421, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6136267759164489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3370443342045891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3396881100262297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.007207410650768908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16100445053082085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.001757207227235269, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5437170445014005, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6136267759164489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4332480153125014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3370443342045891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.105380510453248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6241138889125919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8965895489647709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11259242969714421, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2603946487242441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8279864800740367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.207933662631012, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8989524987655522, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.798209479233723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4178763847486997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8997250446135299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6241138889125919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7475101936947139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11259242969714421, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.642591804035495, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6136267759164489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4332480153125014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9123951889290267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6968146214190503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3964801862332876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8652979986518631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.618360025842617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5359555210284646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.015017705305631582, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5456146817786134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6156644719941392, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8470796477280187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6079647562567514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7415825605436717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.640875213838211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1945414220058863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21890564841540877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35515267982076215, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7622135975355193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6136267759164489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4332480153125014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3370443342045891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.105380510453248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28342209694223325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.087973245465232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6305126641136107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8965895489647709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7503778237602632, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29654608001664773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4428576398751911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9419119962945884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4696964754768826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3960307202719127, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7169833967414802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.1371485978473475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9932135116668703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8063086102865273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49015979044051516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22757955441679525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2211312252002249, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.168946048403408, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1966247506491476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26570563088534616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2696826944335142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6021661826175024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3921586534927989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1834417130514665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4428576398751911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05778363320694074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5962675040774583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.588666933706823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03968453680662297, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.773747734671706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3684247531435603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7169833967414802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9102634240400143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20745888842474272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.580811168483208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04382849725170629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14309693279593777, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44877717160901787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.044970209432517505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1688230496835492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4038120156310273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5243288835549307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.035369699844930186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.786632549728106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9192907133123313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7131057031659815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.312034929450887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7359350961421267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.035369699844930186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.017604073507211382, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137209151474285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6919581770052843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.43298528868001795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5525573760803765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29654608001664773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1688230496835492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.3262730222623675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8816831818127233, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.035369699844930186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2984553308126197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44042351320241435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4428576398751911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.018595384653679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5827823995063066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1966247506491476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44042351320241435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.018595384653679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.201364018989513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6811794996564444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9520282981169732, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.773747734671706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29654608001664773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.153328106573909, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9717178884464182, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49015979044051516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04382849725170629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2211312252002249, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0676117297999796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2740923302970502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7169833967414802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.1371485978473475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1489253123807046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3068031794032677, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04382849725170629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2211312252002249, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0887224635823833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.014478625915657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0902170318163842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2898895600897823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3120949775298807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.588666933706823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03187180075957644, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137209151474285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.245667582958843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.5860066665043115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5856024687879684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.017184138478533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.786632549728106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.775486279335468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20804795471741522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7169833967414802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.312034929450887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40251953083067826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47151831425481205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37727684876089174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.017604073507211382, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3923251528697644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9820258150442622, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29654608001664773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4428576398751911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.893056060018931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3902479829121748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4295275214704529, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0041367058969324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.827031587590426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5286360576025009, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9419119962945884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.773747734671706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137209151474285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.878248172478687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.902298483318819, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2172157560455235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.035732613995935525, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.331594438466086, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.786632549728106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2559017126792822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6919581770052843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40251953083067826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3491952462334985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.017604073507211382, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6874861649842408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29654608001664773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0902170318163842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9102634240400143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12876384053402046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14309693279593777, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.0976132458909085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7533896259293384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44042351320241435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0902170318163842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.018595384653679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.580811168483208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12876384053402046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14309693279593777, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137209151474285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6919581770052843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.3709018480104325, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.995312745145364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8663965423401689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3905222572741899, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42319478162191715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1688230496835492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.3235207924585115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3433722943204969, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2100594207434458, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.01653493520350585, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6734769540428474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.014478625915657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7419097521900375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4796489552728027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19344054524840415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3291206716929278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.588666933706823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03187180075957644, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.282149512264526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29654608001664773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0902170318163842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19344054524840415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03187180075957644, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.030734543058048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1966247506491476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44042351320241435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1145364306724006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.018595384653679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6563321829521875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3921586534927989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5258315052038459, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7015533492712018, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137209151474285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0902170318163842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.995312745145364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6946187758809765, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47151831425481205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.588666933706823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3209687322330623, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.030734543058048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1966247506491476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7917351723567397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2696826944335142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6563321829521875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.260469348407363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29654608001664773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0168792272187075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.822302166835606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19344054524840415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.111176637718401, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03187180075957644, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1994749869315013, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29654608001664773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1688230496835492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7526648286197416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3206411243484832, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1966247506491476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.014478625915657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0902170318163842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4796489552728027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3120949775298807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5159654615238725, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2343480605795034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137209151474285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.245667582958843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7030177816025585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29654608001664773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1688230496835492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0840634261147337, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3740547274594802, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9419119962945884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.773747734671706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2740923302970502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7169833967414802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6922981304180436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9932135116668703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1489253123807046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49015979044051516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5241797816269586, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3644533380897563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137209151474285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6919581770052843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9177136262293655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7995733104272447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4788802237449003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2632847052249176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137209151474285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.245667582958843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.095019505934713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23176850601933863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21928177285984013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.030734543058048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.773747734671706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.036870475327298036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2696826944335142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.1371485978473475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2292853887329125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1224806977984567, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6563321829521875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12433970358237897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2211312252002249, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6874861649842408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8215290003301714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0902170318163842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9102634240400143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46537382106315583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.580811168483208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12876384053402046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1877315617178763, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.030734543058048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1966247506491476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5492374968899487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.024292807510854143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.642328501273503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2170545970007318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6563321829521875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19320408190337862, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1966247506491476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29654608001664773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8816328401507074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.996913726336602, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06766131661428965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5793362388122638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6874861649842408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3684247531435603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1688230496835492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20745888842474272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.580811168483208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.035369699844930186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14309693279593777, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6874861649842408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25698470244281585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6932828329900276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9102634240400143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20745888842474272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.580811168483208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39512152672863454, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14309693279593777, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7539751103734049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.282149512264526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.014478625915657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7657272256724208, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4796489552728027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19344054524840415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7585013470674866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.588666933706823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03187180075957644, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9977997061070782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.775486279335468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20804795471741522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6919581770052843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.583589100649459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5786532161472301, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9365105062506583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9034496625589001, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4701134721862577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1966247506491476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0041367058969324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5771839165586471, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1355978419781319, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1489253123807046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6811794996564444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4458803289831663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2211312252002249, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1966247506491476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44042351320241435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.573909776337473, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.018595384653679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38378403016210216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3998476696463582, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6911167649366771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8520621775445669, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14309693279593777, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.030734543058048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1966247506491476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44042351320241435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2696826944335142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.890802416948618, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6563321829521875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35296009886993707, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20804795471741522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1688230496835492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.2769496765586545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3947570028213571, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.035369699844930186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.020185867719397822, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6874861649842408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3684247531435603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09517907425300887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9102634240400143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20745888842474272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2737603288154888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.580811168483208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04382849725170629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14309693279593777, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.498492809239931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29654608001664773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4428576398751911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5899214408596595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11360294627791867, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8094095866997564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24242444518225523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0902170318163842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.457239942772119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6498370363461496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47151831425481205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9813173733751613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.030734543058048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.773747734671706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.471932094887522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7169833967414802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.1371485978473475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9932135116668703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1489253123807046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5135332660746456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07061723019599282, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28685327343647493, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.766725128704768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8854478982620053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29654608001664773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8879765889297695, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690615057663154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039506906057239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.52517698563148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3120949775298807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06359045876929953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03187180075957644, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9472456896120877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5182504472577107, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7949822854855764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9006078329409697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.1371485978473475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9932135116668703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1489253123807046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49015979044051516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04382849725170629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2211312252002249, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9419119962945884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.773747734671706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2740923302970502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06729922265485966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.1371485978473475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9932135116668703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1489253123807046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6811794996564444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04382849725170629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2211312252002249, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 4
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9925
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.1974874036347516, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.527945166556696, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.213797392089066, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.9723390332858126, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.104479764996638, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.516184189226841, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8652979986518631, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.04505314542603456, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.25891224556361736, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.35515267982076215, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 463
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24589007609430513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8752827974842483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7985376354108391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1886056630762787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4542253348036893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8149315367837393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8938643790967893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9013215623292667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4132438022415901, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7748624668775432, enabled: true}
history:
  - [0, 8.054291726415766, 0.1480323973878639, 0.9607938802517105, 0, 39, 1, 6, 10, 0]
  - [1, 9.490108158812623, 0.41728953602174945, 1.499668838493723, 0, 138, 1, 6, 10, 0]
  - [2, 9.869495181367038, 0.4496165834073237, 1.488651097436766, 0, 283, 1, 6, 10, 0]
  - [3, 9.869495181367038, 1.166855787423835, 2.131163594657079, 0, 300, 2, 6, 10, 0]
  - [4, 10, 1.901384160947461, 2.4927817765221727, 0, 463, 1, 6, 10, 0]
  - [5, 10, 1.9024146998466287, 2.407858618558647, 0, 500, 1, 6, 10, 0]
  - [6, 10, 2.0815555470263325, 2.5656675364011123, 0, 600, 1, 6, 10, 0]
  - [7, 10, 2.029119901390057, 2.583571891079504, 0, 700, 3, 6, 10, 0]
  - [8, 10, 2.026245769387166, 2.360580865350928, 0, 800, 3, 6, 10, 0]
  - [9, 10, 1.9479338067718794, 2.7183788839135654, 0, 900, 2, 6, 10, 0]
  - [10, 10, 2.3488161561288883, 2.4509649813340055, 0, 1000, 2, 6, 10, 0]
  - [11, 10, 2.7056128051511075, 2.9907182888182597, 0, 1100, 3, 6, 10, 0]
  - [12, 10, 2.7216621338014706, 2.8789847531009936, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 2.5130052528947275, 2.5523276442737743, 0, 1300, 2, 6, 10.01, 0.01]
  - [14, 10, 2.8235298670110183, 3.050820887894188, 0, 1400, 2, 6, 10, 0]
  - [15, 10, 2.746393372535177, 3.1504492455204867, 0, 1500, 2, 6, 10, 0]
  - [16, 10, 2.5563378383491737, 2.909850012277836, 0, 1600, 2, 6, 10, 0]
  - [17, 10, 2.7374258163120206, 2.95784308298775, 0, 1700, 2, 6, 10, 0]
  - [18, 10, 2.617829250314811, 2.7788274070495254, 0, 1800, 2, 6, 10, 0]
  - [19, 10, 3.0208703296437176, 3.2441350351592524, 0, 1900, 2, 6, 10, 0]
  - [20, 10, 2.6947986794638603, 3.3005409854714465, 0, 2000, 3, 6, 10, 0]
  - [21, 10, 2.493618174764011, 3.3622078900850814, 0, 2100, 3, 6, 10, 0]
  - [22, 10, 2.4118707473266534, 3.138850069063824, 0, 2200, 2, 6, 10, 0]
  - [23, 10, 2.5939570586441874, 2.9112591149064118, 0, 2300, 2, 6, 10, 0]
  - [24, 10, 2.239625592971826, 3.0409419020865633, 0, 2400, 2, 6, 10.01, 0.01]
  - [25, 10, 1.4970805221072732, 2.233027707338149, 0, 2500, 4, 6, 10, 0]
  - [26, 10, 1.6878954304409601, 2.398111795013517, 0, 2600, 4, 6, 10, 0]
  - [27, 10, 2.063205866078151, 2.969402530693481, 0, 2700, 4, 6, 10, 0]
  - [28, 10, 2.5112411757451176, 2.8440906950571985, 0, 2800, 3, 6, 10, 0]
  - [29, 10, 2.4365917084967323, 3.0797730928178093, 0, 2900, 3, 6, 10, 0]
  - [30, 10, 1.935194631144495, 2.7382445768132277, 0, 3000, 5, 6, 10, 0]
  - [31, 10, 2.118724780671573, 2.452534692043579, 0, 3100, 6, 6, 10, 0]
  - [32, 10, 2.45192377151972, 2.9039868283475068, 0, 3200, 5, 6, 10, 0]
  - [33, 10, 2.545348952661415, 2.818993979193725, 0, 3300, 6, 6, 10.01, 0.01]
  - [34, 10, 2.6562102412245356, 2.889087810224111, 0, 3400, 6, 6, 10, 0]
  - [35, 10, 2.3138578233680054, 2.6005942611570605, 0, 3500, 5, 6, 10, 0]
  - [36, 10, 3.0774999691830995, 3.1293441367795642, 0, 3600, 5, 6, 10, 0]
  - [37, 10, 2.3353945579307878, 2.920280776112054, 0, 3700, 5, 6, 10, 0]
  - [38, 10, 3.342221567669551, 3.443008169590221, 0, 3800, 4, 6, 10, 0]
  - [39, 10, 2.9474299456780706, 3.3938574805453747, 0, 3900, 4, 6, 10, 0]
  - [40, 10, 2.75151559200684, 3.3108229530018116, 0, 4000, 5, 6, 10, 0]
  - [41, 10, 2.5478509092220434, 3.079309168522236, 0, 4100, 3, 6, 10, 0]
  - [42, 10, 2.2175934803975847, 2.9056476790344097, 0, 4200, 5, 6, 10, 0]
  - [43, 10, 3.066861011648927, 2.903260619699514, 0, 4300, 3, 6, 10, 0]
  - [44, 10, 2.9401364589635146, 3.2850391992821844, 0, 4400, 2, 6, 10, 0]
  - [45, 10, 2.9528399767880114, 3.4115599975593005, 0, 4500, 3, 6, 10, 0]
  - [46, 10, 2.4074172349548473, 3.1646593979990745, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 3.123509674418115, 3.3541213420866174, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 2.8714855300474484, 3.4816502076227542, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 2.831076731330571, 3.284207145567092, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 2.56438289165904, 2.99967794202965, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 2.637103136490162, 3.073212153772457, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 2.9074075067072895, 3.3183610591681543, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 3.1716869859536003, 3.2967568135508913, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 2.613471182993936, 3.1242200534869804, 0, 5400, 1, 6, 10, 0]
  - [55, 10, 2.748234667513295, 3.113189601621, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 3.302812066763999, 3.5141022749381534, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 3.2134849365157585, 3.515801184997574, 0, 5700, 2, 6, 10, 0]
  - [58, 10, 3.4190861574683193, 3.735858131538116, 0, 5800, 2, 6, 10, 0]
  - [59, 10, 3.040130450102418, 3.509836436271864, 0, 5900, 3, 6, 10.02, 0.02]
  - [60, 10, 3.1675353443333143, 3.378559034997638, 0, 6000, 2, 6, 10.01, 0.01]
  - [61, 10, 2.856908132730276, 3.2694255894661173, 0, 6100, 2, 6, 10, 0]
  - [62, 10, 3.449223578164681, 3.6253966793788885, 0, 6200, 2, 6, 10, 0]
  - [63, 10, 2.270979379754613, 3.0429125510958914, 0, 6300, 1, 6, 10, 0]
  - [64, 10, 2.9669515903055905, 3.3516401199100123, 0, 6400, 2, 6, 10, 0]
  - [65, 10, 2.739173661812422, 2.9651084883247982, 0, 6500, 2, 6, 10, 0]
  - [66, 10, 2.637887886371027, 3.2475152490309402, 0, 6600, 3, 6, 10, 0]
  - [67, 10, 2.6138588976983455, 2.9092582935917886, 0, 6700, 1, 6, 10, 0]
  - [68, 10, 2.0523043479690086, 2.808684890425828, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 2.3046888681307633, 2.6198624863583055, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 3.190721870445028, 3.0927192967471147, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 2.3574977623771645, 3.016468837827035, 0, 7100, 2, 6, 10, 0]
  - [72, 10, 2.7465308134222552, 3.2073756781258576, 0, 7200, 2, 6, 10, 0]
  - [73, 10, 2.8839701124122, 3.180352850383567, 0, 7300, 2, 6, 10, 0]
  - [74, 10, 3.1102252076999006, 2.983448204602194, 0, 7400, 1, 6, 10, 0]
  - [75, 10, 2.8686806700207206, 3.0882455873086823, 0, 7500, 1, 6, 10, 0]
  - [76, 10, 3.2185391204741354, 3.043273736775196, 0, 7600, 1, 6, 10, 0]
  - [77, 10, 2.8305233754902166, 3.2567083219010566, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 2.603201676687897, 2.959841912213827, 0, 7800, 1, 6, 10, 0]
  - [79, 10, 2.971481260074679, 3.489227874608999, 0, 7900, 1, 6, 10, 0]
  - [80, 10, 3.0077663307560663, 3.690352640211484, 0, 8000, 1, 6, 10, 0]
  - [81, 10, 3.3893739831621117, 3.4528419566719677, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 3.0636706634722746, 3.495532057758731, 0, 8200, 1, 6, 10.01, 0.01]
  - [83, 10, 2.7766787976058906, 3.1878872824873343, 0, 8300, 1, 6, 10.03, 0.04]
  - [84, 10, 3.454736379214016, 3.670359595385686, 0, 8400, 1, 6, 9.98, 0.04]
  - [85, 10, 3.3934259460766105, 3.653801757065763, 0, 8500, 1, 6, 10, 0.03]
  - [86, 10, 3.8054995978563495, 3.7620939009417, 0, 8600, 1, 6, 10.12, 0.06]
  - [87, 10, 3.216955896989733, 3.807397083465056, 0, 8700, 1, 6, 10.06, 0.03]
  - [88, 10, 3.5656729228130115, 3.5898948671216577, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 2.6967503717389785, 2.9423259415443015, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 3.4772489006632696, 3.5228510629856933, 0, 9000, 1, 6, 10, 0]
  - [91, 10, 2.7801906470627014, 3.339334752404132, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 3.114685155381474, 3.6699074425689004, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 3.0133312311300178, 3.361629775753453, 0, 9300, 1, 6, 10, 0]
  - [94, 10, 2.735910717032094, 2.983935689456921, 0, 9400, 2, 6, 10, 0]
  - [95, 10, 1.8031786895010378, 2.6286014423373016, 0, 9500, 2, 6, 10, 0]
  - [96, 10, 3.1251989934763627, 3.17303031433156, 0, 9600, 2, 6, 10, 0]
  - [97, 10, 2.444127603176503, 3.01783916855811, 0, 9700, 2, 6, 10, 0]
  - [98, 10, 2.443594946787589, 3.2099487767599513, 0, 9800, 2, 6, 10, 0]
  - [99, 10, 3.5173639933873577, 3.567244090591996, 0, 9900, 2, 6, 10.01, 0.01]
# checksum fnv1a64 9bc12cdcaa9256b0
