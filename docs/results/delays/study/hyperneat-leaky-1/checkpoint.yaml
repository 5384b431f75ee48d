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

rng: 7306479136051333337 7373710351677564825 17035419161655942957 9240727244446571278 13017190642259309755 1896143927409804694 14580759107433140989 5871129046904781316 8114095536505869711 17405329244003150443 8574038691373511954 1366607919713908853 11510571225945658711 10918650646724836825 13958622914242252702 4692483737445712551 14028834565054491581 11031897392976515672 10557646624078952787 4321567618225672666 6042666027268751495 4050164150006567375 3254332188539088746 13420044689828005183 10415379909218112620 11188943885545397495 18172163881486417887 5620544203068136447 11540048332750265763 9854237124284680070 6953240569711516278 8239716770568306735 14802125793989998854 1643953842388642712 7699801437323104426 10574090530735791127 14865023456886495487 4242386401218613811 4640994370262282934 8521650114685585462 13869541378682542246 9353195220750335297 771185212106958880 19605293709327971 1008202386623525851 14417871910427297921 3138725440769722529 4467720969857765515 7617377929988908738 15607789793688890294 5017716032767049766 5429814396696360417 10069672796595599967 17076701126107186357 13851236986461632993 7933823912499860239 11819659260279513093 10764740313943255962 1166688544940392437 14668036419240315977 7612974831139036261 15664119371080152963 7791268279763957218 15550560595220900891 2979317687220327073 15840099287724175741 1420202425366660030 1541511671113109991 7547159088106340172 12104428777762193009 7164383052818052904 5470180481255861888 920290780864482169 4956297913062780958 16308455093976120865 11862104327834153519 10810469217412842982 2156816464404996151 15321037279783949787 9468588912996165784 16565211125540033598 918899409587700258 15769619614383505230 7880434112577031126 12966528824688980050 8186511607253916555 5585006769177155197 5732182981491807115 1412758473272962305 10950004108332718379 6198230161956419597 3604696872137002800 14206426889128521166 13523944274347352804 5322284304571982167 215133271942667404 2058405192341255050 8778479475754459823 9211231994012242630 3013260280176095931 9485569054785221587 3478051237766810079 1820126476127111982 16269953421897638685 12802376924125372452 13134387293941751967 8814764259234974065 15605283253731433116 5784412381535376412 17289210953868657899 10342790071787060395 12764199843331255042 7265173244731191475 15824384515065139141 10907987106809124745 12592501692563514052 6076157473698518133 4048722538800921202 16567282917281170003 11290239597598647759 11289355490801373254 13894320461483993638 11222286230215240697 15214234175023345196 2211582714644576509 17491617655746149367 1902135793520599875 6633515907751715191 1532183045507713481 10116389284574179251 6552021304617787309 2866986736217396309 13279938360938552873 12860663989482149809 5109153612576057522 7211330611076528954 12970629168195526224 15177436071818602561 18008990461463483508 16686906902791358725 3996676474835315177 4292240890808463494 16528809974919302416 18230986209544354028 10043148612985570854 2054394421543689496 4073264231092289863 1330212498629551577 3376016423642069857 18180817413644061055 9441611856845116337 9679841009886955728 14681347182573129 11280207511212951020 14512176996606977160 14864195019734761374 3355712840244610554 10203276098681399035 7402486811043555539 10292788242816083128 7787233651715804245 10463907790144334579 8292974326542726039 17149640640261709664 9667185326026825497 3444438601265417348 2239809649028613754 5466511469155740891 14552804559286743419 10977901735536224265 8708831732268262605 15461556004471068692 8331169900923001030 7046697617656621626 2600587303076604705 4111993335787143360 6483195602064676949 1840793311619104885 14071879845190957521 4437742429729166506 5543882956317727305 3965180080780542230 10173168934093094365 7746263125893414769 1303494239143958054 5674391500319303719 15569622186744619601 8729182849876699798 10158244257598252480 16334261898073602224 16970476644425988890 11588462973472852807 4351517363039249636 82377429002251060 14699966800229057962 12379425026100453075 8846426327164147838 8316157582248584899 10993649545038085161 16172333445124901186 15426784761080545577 3593447789304149780 17608537048625777476 11876281648188619651 2314963756976071773 4476003045595434875 18178021838664589574 12890493282019780146 2304741165084983783 7525002016960184278 3692859968017616162 11421158678413250978 6798934929755683030 4783551394503764890 5291176474531590102 4411272459298076585 13591389488121207534 10776956165413391413 8784698313032910374 17269405264515276271 12630608559866222747 3536859682793243205 12467717525080381400 12362371986167795249 13109780400434202707 5296809300441432435 1755711739020917828 1849130649986329082 9006065031997985982 1337113368168013396 13731234512337113902 15868374101868090657 10349581561168337732 13553219807374054381 5743744241981500582 14994869382953180970 12059983507735345818 5765772596146859706 13911264447062603421 12529373418709348402 10857339429295274533 16603980266078349351 409002315617556182 9533033742472947513 9010867071630244332 6517536537430092818 2120466000593981224 9203444244268126338 4874993325923742022 1660726176164137844 7537222949451302621 15113395120174165274 641124700008869890 14611184027721430988 13274298632925073089 12218223302043643074 17784845126191899244 15552027010261161471 17261585844701254433 4442714084764145370 3895319247368745724 3684594919117520622 1422558099711031982 17269888110320226621 10512602404490256279 10344609096143470929 17617941227944337803 1833806308094097354 15260886727213641911 6897961937818097722 9020230449180242401 17096283454305993724 18044002598192068581 18309622534793311071 11640634382227368887 9969846599783233350 6757680032012972537 16332314350263358035 848132136756030088 7205570590085786697 12178054051988039472 5113450841447196721 6539063496876746092 13386601294177547992 4679512901103052149 10646272156343473471 2540851394714764813 1355760804858766365 12294814571506847076 9244556945885461481 5493164978148814983 3088050398587788354 12153454287604195989 15327653364057058014 1645250058532786243 17809183382767077999 6539848796852628383 2452338647844396733 3234220256647228003 4347425368211502086 12511881156756064814 1650766153184567990 3633747290177595012 18241028494647327465 6489065508754092491 11004909442561168488 411861305418145831 10461095180194654092 16796624484769945084 17651756533884601016 5215601721326181126 879845238558941723 70
next_genome_id: 10100
next_species_id: 28
threshold: 6
innovations:
  next_node: 11
  next_innovation: 18
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [1, 5, 1], [1, 6, 6], [1, 7, 10], [2, 5, 2], [2, 6, 7], [2, 9, 14], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [4, 10, 16], [7, 5, 11], [8, 6, 13], [9, 6, 15], [10, 6, 17]]
  splits: [[0, 6, 8], [1, 5, 7], [2, 6, 9], [4, 6, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5134042094685224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9678984696745772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.199653698115718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7789405319449947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8333939427504657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.072395572731246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6585420730873754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.231130661088117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8989767156806154, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6498223732106485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.334425728732272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2046307355301105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3519986124732366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4396753809732784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047939041867094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.72458367907595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15851271741438788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.87515338115867, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.4372524599282475, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11204867478491004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9507794377898535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.218144119739868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5991611631458446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.19158425773414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.099902527003813, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9128060854398146, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.218793330021268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6385556518475344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26049438571606787, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.94876362196722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17859572917574304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.0061653309842122, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.523517763007117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.525069118537361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4242796884053712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2877966130745754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9128060854398146, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.066644139838376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.199653698115718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2044922392773225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38205510811841004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2455051296102788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1982517948207605, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7922156220579595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.335766732377907, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.523517763007117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.039341307820982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3254011216997272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2052410194525973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15851271741438788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.335766732377907, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7336882447694131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.457613762624711, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2044922392773225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5090287821359167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8226758080572207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.369972735508147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.703647142836532, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30603533066681554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.43980753144438, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.349279056555856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.348576392836741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17638965599875545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8447118987396964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20992098479106885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.560801519472744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.335766732377907, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.584346353913945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7078982460209855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7125862354200938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3578915908236415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20992098479106885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2616457161801815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.094493455979886, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.530195519769167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.793561875755041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.430817494185258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.374906348793111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4311507331996407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2463325497329913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17859572917574304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7177628712838824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.076244025086706, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23968533985727225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4776872223420354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0771401747018417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.94876362196722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17859572917574304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.111651334278459, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7789405319449947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8724228080313097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.091522656905814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6447846248752753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8624750214587658, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4221456688040635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.523517763007117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4311507331996407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2599344363355789, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17859572917574304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.021230111414046737, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.173853319129941, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7789405319449947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4222824877205336, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2463325497329913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0069229518674339, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.671619799746201, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6116920333922673, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.530195519769167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.6571797456874044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7789405319449947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2463325497329913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36710284918439334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.109613525652071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.87543768988398, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4221456688040635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.793561875755041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.457485949356596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.311642315950533, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4311507331996407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4425910626956373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04953644849747918, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7177628712838824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.076244025086706, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.384890117867955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3541219123043673, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02312903847437607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7125862354200938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3083314099514267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05616510745068258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.311952986477535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1651424011291507, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.530195519769167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.6571797456874044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.119346142670485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.47628537067118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16387885081272724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.671619799746201, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.326888372088205, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4221456688040635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.793561875755041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.457485949356596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7709722057790457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4425910626956373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17859572917574304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7177628712838824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.076244025086706, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.66851847961805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4833429369417463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17638965599875545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3578915908236415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20992098479106885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.834560477823414, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9678984696745772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.801553605623817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7789405319449947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20325832853993628, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.545267275731971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.332437082398365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3986177890903069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7789405319449947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5478487579060558, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8724228080313097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.091522656905814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27730348574798935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.545267275731971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.25395085982408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7789405319449947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07418141481068552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6044302674825578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5134042094685224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6849821219314998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2589433201570888, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45837693776867783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8015109907365825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.547048671125473, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2728425948646358, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17859572917574304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7008483995366332, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.218793330021268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9592028692064396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.609125408773235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2763916038396474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.94876362196722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.555199235917637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.094493455979886, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.782024807360368, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.285139354825103, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17638965599875545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3578915908236415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20992098479106885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.800173224375788, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4221456688040635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.199653698115718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.1868616913338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8140583055436121, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4425910626956373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5904712331121907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7177628712838824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5779286478369263, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.299157481373696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7198081636407123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5134042094685224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6150596477471466, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5400953293745667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.219101702941989, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8005957338839502, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047939041867094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48907082207182717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.768628999420121, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7336882447694131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.199653698115718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2044922392773225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25542242190138653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2455051296102788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5090287821359167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18545894709087613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.369972735508147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8458023039461167, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11204867478491004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.584346353913945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5054150521276691, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05616510745068258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.780844666577325, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1651424011291507, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.021286839547428, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.744984368858249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07418141481068552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6044302674825578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4172392979780155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8624750214587658, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4221456688040635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.793561875755041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8536093431626384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.885181082422403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47962755964847015, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5575124909784295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5134042094685224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6971172053727654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.076244025086706, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.052903633046491705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.218144119739868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06910530318511898, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41908642378680727, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8291421614231693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5088974075396918, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9128060854398146, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4011095542312724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.013626104495468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5825527854240609, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.072395572731246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.154656111382932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.523517763007117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.098013711363068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17647698457958733, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2086656774645013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15851271741438788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.779073512661578, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.885181082422403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8005957338839502, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7151043295401694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37799709797624714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9128060854398146, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2546051008730217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8114045147258415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07418141481068552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5333961631749844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9102601374984534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1885419667655452, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2800788050295338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5460290324537262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.37979557539547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5446637941251191, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5750216186936408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.231130661088117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1083279516527575, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7297716732029385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.885181082422403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8724228080313097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6469643762789952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2947736987314701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5857102956946245, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9128060854398146, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2800788050295338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.199653698115718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5825527854240609, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.6342411279708413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.231130661088117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.523517763007117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.952663807529211, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3254011216997272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2086656774645013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15851271741438788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5975626014962, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7022673178089276, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11204867478491004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.584346353913945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8454876633295485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.740903435644576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2098334140240499, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6625486215019145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05616510745068258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.842150203672026, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1651424011291507, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8426033346601591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.965744780091078, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.006097314143228075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3254011216997272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2086656774645013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15851271741438788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.672142547820281, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.260184425621612, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9678984696745772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.623767209469606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.5806740541688784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7789405319449947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2675003590864464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16387885081272724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.13033854783885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5009108414256433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.885181082422403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8724228080313097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.091522656905814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04776984606372703, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0937814060330773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9592028692064396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46760557681715587, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9127624136212509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7906595715716798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.3629685846811976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.076244025086706, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.523517763007117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1789595313748276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9731244408328139, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5313194342961607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.00258690650561, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27730348574798935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2800788050295338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.199653698115718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5825527854240609, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.072395572731246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.299625363926526, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.384890117867955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3160598373545804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.902071822592441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02312903847437607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3935709399748732, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.28990486749064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20023772016433483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2763399802506674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7789405319449947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8005957338839502, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6585872408993314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.904734893544261, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.6797570786653955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.094577870562795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.796362250399768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07418141481068552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.038774191621484, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8393585691264662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48907082207182717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.149796741178249, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.398967552168032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.0330622907606255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5825527854240609, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2455051296102788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.072395572731246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.369972735508147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.768406951101919, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.523517763007117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1839015508802317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.219101702941989, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07418141481068552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2455051296102788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.72458367907595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48907082207182717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8458023039461167, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.801553605623817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.902071822592441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2890716553249699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5134042094685224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.335766732377907, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7336882447694131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6490078636576677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17638965599875545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3578915908236415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5843007134166474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.846238170079219, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.094493455979886, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.218793330021268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.383166519452631, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2763916038396474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0378770425205652, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5134042094685224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.094493455979886, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.523517763007117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.094577870562795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.219101702941989, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8972378057154814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047939041867094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.72458367907595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48907082207182717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.8889831782654505, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.912376854787265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.511207703891512, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1785779947379278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2484663123546587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5134042094685224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.570980868286849, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4221456688040635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.801553605623817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7789405319449947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3907024441804483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.091522656905814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2108114367215076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.716807610862789, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8458023039461167, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4221456688040635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.793561875755041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.457485949356596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.9922276892547828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5229670882265136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2949443471766737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3268434844973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2661253332553622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7177628712838824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.076244025086706, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.6571797456874044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.098013711363068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.364157746268566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15851271741438788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.86564369506769, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4330011940933954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.559999163123274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.218144119739868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8005957338839502, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3290028992836156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.252082303336417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.433958565814106, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9495011557209048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.69953423979335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7789405319449947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0145346413471747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15851271741438788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8849379144055389, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.40726316505299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2520801365786052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07418141481068552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3254011216997272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48907082207182717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8624750214587658, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.010727814900371072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.801553605623817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6037462492558197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08345190616730525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7473303063859258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2962657390300115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.867452110825615, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1651424011291507, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4221456688040635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.793561875755041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.372048648447999, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4425910626956373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27730348574798935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.545267275731971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7336882447694131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.801553605623817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4999876444902376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7789405319449947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4629325068781637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5090287821359167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5843007134166474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.189487506370406, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.640436776667127, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.584346353913945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4192446651224278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5134042094685224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.867452110825615, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.801553605623817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4327208765793191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.098013711363068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.053271223033831416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5045115876402156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2086656774645013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5946000475194564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8458023039461167, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1916578659200994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.885181082422403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17638965599875545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3578915908236415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20992098479106885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.110262529115391, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.218793330021268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9592028692064396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.189898863627471, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2763916038396474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.94876362196722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10434356480926439, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.378345558316318, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.094493455979886, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35491145508520044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7205714569790427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3612611187541541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17859572917574304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9128060854398146, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.25395085982408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.020565528349404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.131909961659419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25169201369033556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6849821219314998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118553229745627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.523517763007117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.529964577041258, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.392751212720642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16387885081272724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.552110475635169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9128060854398146, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4169660145748684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.218144119739868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5825527854240609, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1394658514560838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.265553212609902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2635700604018325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.902071822592441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02312903847437607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3935709399748732, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1262705479571586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2716573791623644, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.363030611869396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.25395085982408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5890925178327224, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.131909961659419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.652457216424309, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6044302674825578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5134042094685224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6849821219314998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2589433201570888, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.496521667706373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36684938119105953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48907082207182717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.490456164118743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8624750214587658, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4221456688040635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.3506721832352016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.254447686361587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7789405319449947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07418141481068552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3907024441804483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48907082207182717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.716807610862789, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8624750214587658, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.530195519769167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.6571797456874044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.520731685622132, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7789405319449947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49954560884806265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2463325497329913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36710284918439334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.671619799746201, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.86564369506769, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9678984696745772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.199653698115718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1225355995926667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2455051296102788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4324947720303713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5843007134166474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.369972735508147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.779386754549375, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.530195519769167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.6571797456874044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9087658265839986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03330588972260953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3751469559864442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2463325497329913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36710284918439334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.671619799746201, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.86564369506769, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11204867478491004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.584346353913945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7125862354200938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4775755452340458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.867452110825615, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1651424011291507, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6250775335908003, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4755794413625922, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.775466101594418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6840624010303706, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04382564355402163, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.8622826063290665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2533648306463636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5173811093858958, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2696054743508861, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.634058900593344, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.044262426803309, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.572375074533815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5997188854711846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.305004965431573, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11638337898681061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9128060854398146, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7336882447694131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.762438233517609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1005850182570851, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9985451658743117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5090287821359167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5843007134166474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2088983156337845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8458023039461167, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.199653698115718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.072395572731246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10116782443710665, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.719194165115353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.891265232627205, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.384890117867955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.902071822592441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3935709399748732, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7744450048879346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05616510745068258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11204867478491004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.25395085982408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9282260305815186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.131909961659419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7125862354200938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4667797991421887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6849821219314998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2589433201570888, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2046070281694827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.199653698115718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5825527854240609, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.072395572731246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29569239729414104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.400217077196193, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.578429228399226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5761220292644085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6044302674825578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44226739150351424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.335766732377907, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.306680362532327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.131909961659419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7250542265986639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13926691945715752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6849821219314998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.094493455979886, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2800788050295338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.199653698115718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9450736291816244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.885181082422403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8724228080313097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.091522656905814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.092518495446108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.199653698115718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9355971461379022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.755524529230282, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6044302674825578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.072395572731246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8624750214587658, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45837693776867783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.287699041240699, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.711099413494279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26948349280065576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.122667383667293, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4615428033791082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.723761881454218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.571175060041587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0981192169955376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17638965599875545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3578915908236415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.001119829296492, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 11
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9906
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.2700632269211982, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.15789054887832044, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.5189701391316675, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4022132687489153, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7070763071772943, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.545267275731971, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -4.1045054834198975, enabled: true}
  - id: 27
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10027, 10045]
    representative:
      id: 10027
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.782024807360368, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.285139354825103, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.17638965599875545, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.3578915908236415, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.20992098479106885, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.800173224375788, enabled: true}
champion:
  fitness: 10
  generation: 11
  genome:
    id: 1194
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.272618746139762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3239501955694993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31997583061440515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.643920306929849, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3482289188000659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3162728197342164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5470208733131063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2946430364335895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1409079894280515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0377125770136773, enabled: true}
history:
  - [0, 0.8098154000889461, 0.017726615518476648, 0.10425008527113482, 0, 95, 1, 6, 10, 0]
  - [1, 0.8098154000889461, 0.010188224224804487, 0.0824381389182075, 0, 100, 1, 6, 10, 0]
  - [2, 6.43877708454071, 0.08362853829971323, 0.647299379499291, 0, 203, 1, 6, 10, 0]
  - [3, 6.43877708454071, 0.07355800205866254, 0.6419642304682048, 0, 300, 1, 6, 10, 0]
  - [4, 6.43877708454071, 0.13295258913685137, 0.8284048327339386, 0, 400, 1, 6, 10, 0]
  - [5, 6.43877708454071, 0.13372399741027693, 0.7159871589444391, 0, 500, 1, 6, 10, 0]
  - [6, 6.43877708454071, 0.2022664314281517, 0.8300788218906355, 0, 600, 1, 6, 10, 0]
  - [7, 8.495421434158603, 0.4759325809145134, 1.4486717012527712, 0, 710, 1, 6, 10, 0]
  - [8, 8.495421434158603, 0.3681387401362182, 1.3080186824537723, 0, 800, 1, 6, 10, 0]
  - [9, 9.991177697215058, 0.480332140829087, 1.5334463588632812, 0, 930, 1, 6, 10, 0]
  - [10, 9.991177697215058, 0.43631695523013264, 1.5468306944673669, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 0.5503663458997144, 1.6563505428451106, 0, 1194, 1, 6, 10, 0]
  - [12, 10, 0.31250733333392544, 1.3120900923696643, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 0.3763969342540963, 1.361117613570659, 0, 1300, 1, 6, 10, 0]
  - [14, 10, 0.6049697725178848, 1.871668832915743, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 0.6608207032108068, 1.7358081975690982, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 0.48728968943363526, 1.4374056617029736, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 0.6491372063446152, 1.7727158685281417, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 1.3279097482171611, 2.515104061796693, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 0.946559645026272, 2.3069398264232337, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 0.5142584320805675, 1.656061941451395, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 0.8324491341267514, 1.8391184574205695, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 0.897059078381385, 2.0610247892950833, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 0.7149495212039753, 1.9889726090374003, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 0.8125332749134752, 2.024037829486461, 0, 2400, 1, 6, 10.01, 0.01]
  - [25, 10, 0.786649022348718, 1.8410199184630673, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 0.6926191578262876, 1.9216574122227736, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 0.6582821862931668, 1.6599757480855473, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 0.4163784169266894, 1.2723626158540402, 0, 2800, 2, 6, 10, 0]
  - [29, 10, 0.43874633399116286, 1.2739216857644449, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 0.8686813805856721, 2.036439650809855, 0, 3000, 2, 6, 10, 0]
  - [31, 10, 0.6392832524801296, 1.891024783727752, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 0.6243199380466894, 1.634476003122176, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 0.8391853007486816, 1.949926071547472, 0, 3300, 2, 6, 10, 0]
  - [34, 10, 1.4127001524295886, 2.8808843476896304, 0, 3400, 3, 6, 10, 0]
  - [35, 10, 1.0630864619054636, 2.4553422521034185, 0, 3500, 2, 6, 10, 0]
  - [36, 10, 0.8067432011418352, 2.2120902607514137, 0, 3600, 2, 6, 10, 0]
  - [37, 10, 0.4617789773665733, 1.5017970798679283, 0, 3700, 3, 6, 10, 0]
  - [38, 10, 3.3140832193811023, 3.7044978445490138, 0, 3800, 2, 6, 10, 0]
  - [39, 10, 1.9495892430205157, 3.0258149434103125, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 2.364842339357745, 3.380108833827126, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 1.816045324474791, 2.9012634307607152, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 2.300495721196911, 3.21849530227157, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 1.8450963290454476, 3.151416043058249, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 2.8487762202603877, 3.8799386953301163, 0, 4400, 1, 6, 10, 0]
  - [45, 10, 2.8117236595042594, 3.7407224175492884, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 2.171446814359892, 3.600442283956689, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 2.0307761912603928, 3.4572775057335967, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 2.73077641848546, 3.7034647917430097, 0, 4800, 1, 6, 10.01, 0.01]
  - [49, 10, 2.782888062025295, 3.704790816650227, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 2.3896577600626183, 3.7052898945746677, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 2.6668394401905773, 3.7824580086856896, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 2.672601145582704, 4.020918853511282, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 1.8766266815832109, 3.301547020169708, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 2.4906644667348785, 3.7043126707546654, 0, 5400, 2, 6, 10, 0]
  - [55, 10, 2.542387709853281, 3.661572623394015, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 2.714547290910636, 3.9384288833603227, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 2.8174637259530266, 4.037666003738669, 0, 5700, 1, 6, 10, 0]
  - [58, 10, 2.4530438221393656, 3.7612214992201145, 0, 5800, 1, 6, 10, 0]
  - [59, 10, 2.7946268398007588, 4.071541843009548, 0, 5900, 1, 6, 10, 0]
  - [60, 10, 2.612439639019858, 4.0604394383544, 0, 6000, 1, 6, 10.01, 0.01]
  - [61, 10, 2.4681956917921393, 3.8265297650089893, 0, 6100, 1, 6, 10, 0]
  - [62, 10, 2.213668790243639, 3.797102931085651, 0, 6200, 2, 6, 10, 0]
  - [63, 10, 2.5686215302386217, 3.83876646427065, 0, 6300, 1, 6, 10, 0]
  - [64, 10, 2.4586431037986456, 3.822386749090521, 0, 6400, 1, 6, 10.01, 0.01]
  - [65, 10, 3.294786755103009, 4.074967045014244, 0, 6500, 1, 6, 10, 0]
  - [66, 10, 2.133934861860738, 3.580430365174433, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 2.439008005915515, 3.633693086835536, 0, 6700, 1, 6, 10, 0]
  - [68, 10, 1.878490219908795, 3.3715183545507177, 0, 6800, 2, 6, 10, 0]
  - [69, 10, 2.5261368701841556, 3.6368205695044957, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 1.7888872080729745, 3.4231419048580634, 0, 7000, 2, 6, 10, 0]
  - [71, 10, 2.11631121712391, 3.3434858627102515, 0, 7100, 2, 6, 10, 0]
  - [72, 10, 2.426752587036132, 3.7266039700435725, 0, 7200, 2, 6, 10, 0]
  - [73, 10, 2.2986832580399774, 3.6240429081028824, 0, 7300, 2, 6, 10, 0]
  - [74, 10, 1.8757784254558703, 3.3834275947710903, 0, 7400, 3, 6, 10, 0]
  - [75, 10, 2.5008500592757548, 3.9422931873337737, 0, 7500, 3, 6, 10, 0]
  - [76, 10, 1.8609840871960004, 3.6252285026837945, 0, 7600, 3, 6, 10, 0]
  - [77, 10, 2.8827648595105164, 3.87869462515607, 0, 7700, 3, 6, 10, 0]
  - [78, 10, 1.8761095595375719, 3.062413627870096, 0, 7800, 3, 6, 10, 0]
  - [79, 10, 3.1084768211687446, 3.811758515521464, 0, 7900, 2, 6, 10, 0]
  - [80, 10, 3.0608065061245817, 4.133631223112555, 0, 8000, 2, 6, 10, 0]
  - [81, 10, 3.1366544615812098, 4.242865089995782, 0, 8100, 3, 6, 10, 0]
  - [82, 10, 1.767213470143985, 3.1368358780001304, 0, 8200, 4, 6, 10, 0]
  - [83, 10, 2.1533110089948053, 3.6183200354570837, 0, 8300, 3, 6, 10, 0]
  - [84, 10, 2.1281714308760256, 3.5933241367042474, 0, 8400, 3, 6, 10, 0]
  - [85, 10, 2.2228322261671867, 3.5698950052899945, 0, 8500, 3, 6, 10.01, 0.01]
  - [86, 10, 2.3868009145103413, 3.896881711502797, 0, 8600, 2, 6, 10.01, 0.01]
  - [87, 10, 2.7484508022865515, 4.2812995599204555, 0, 8700, 2, 6, 10, 0]
  - [88, 10, 3.138325253028605, 4.2567000959739145, 0, 8800, 2, 6, 10, 0]
  - [89, 10, 2.862256674876983, 4.196376241627682, 0, 8900, 3, 6, 10, 0]
  - [90, 10, 2.644335775569962, 4.0825398380255935, 0, 9000, 3, 6, 10, 0]
  - [91, 10, 3.0367225875917443, 4.101777231862631, 0, 9100, 2, 6, 10, 0]
  - [92, 10, 3.3486778383912155, 4.416776784871011, 0, 9200, 3, 6, 10, 0]
  - [93, 10, 3.291367683871783, 4.329722383700624, 0, 9300, 4, 6, 10, 0]
  - [94, 10, 3.704008889303371, 4.491248016810854, 0, 9400, 3, 6, 10, 0]
  - [95, 10, 2.906477496562745, 4.090805725286849, 0, 9500, 2, 6, 10, 0]
  - [96, 10, 2.96550382366145, 4.0671793449498885, 0, 9600, 2, 6, 10, 0]
  - [97, 10, 3.3426337567380617, 4.3563187482213435, 0, 9700, 2, 6, 10, 0]
  - [98, 10, 3.8555950684836433, 4.506098987336962, 0, 9800, 1, 6, 10, 0]
  - [99, 10, 3.7818040565445012, 4.591257095877551, 0, 9900, 1, 6, 10.01, 0.01]
# checksum fnv1a64 2fcce197ae31f688
