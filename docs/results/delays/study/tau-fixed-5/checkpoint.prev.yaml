taugait_checkpoint: 1
generation: 46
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

rng: 1702167574218690785 14416858289568046573 14721235672540803780 12159621303169781532 8234314327998283411 8295243653585156875 17186001574847583722 8638084312118966720 18111879017387406825 10667206427485845927 13364111771474814089 38338015794583194 8254068397961159297 16947577864273693002 1195946613501091587 8814308182152726056 1229873687201283075 12810220779791019705 10039017364035042213 6579480146271540678 9517826686060615037 312276453232341097 10168255025068071764 10888568608324747941 9463970932043575743 13786487080226364882 11075750452668589004 3122338810645239475 3598645271696918055 15512064075667086426 430212561890750361 12010129073438972375 3961445621057556900 14087082361367112582 10980109818541927544 7383621303629218168 14975309115854167341 2144893015451471760 8961205592224768579 7820622596224360770 4766859224056995541 16354516067807222246 4532046473223209464 2807216256381889543 5807127604864516446 14882594583968735667 16393316552134493930 5708962785016607140 18391329291569547014 11072005655021130361 18174299881590285281 8199898271771341042 6655411705740454467 12283737951799834029 8530153607300893178 11893550812720331009 18332571029018939095 10571701842158820165 17526213367315645428 6070747494469631270 1232561732261984681 16132835109603328019 7322336733120078890 16580226397074391717 7694038509332600420 12802211950978220161 16434251283693191201 4263576025431869315 4414577356376073194 18251328813644552090 12008693619859827185 8751135717046320267 2008290155061881087 13246182431638205493 7246597164190347819 5951738615826341976 400242728014156605 7590997450186264136 3317952919806679918 6193308600591501860 5729107245206595487 4780127469574963878 4207264452602051369 14490169434828509799 10525443793690186689 9608939597069288421 5343241023614616 14496664054745831072 8184619251113361551 17077724996738762307 13047021038816606179 16936327149060310512 10752306082117982561 3529202693034346780 1585778119691767310 10790341239652969878 16047562890626644798 13273045470865889756 5083401865107481927 7211039379180694048 5722940295118997521 14571971575830231456 15055186256381361245 5397948861600597274 12778507256155311518 8716872267257666376 6187936878168204001 768783033713658412 9766852279014473854 13662628826640955190 14881016303831582615 5463338316923808086 16550087014068685154 12397947569826960797 17892081619642506254 9939110864826418620 3218317710266080218 8035204167650100698 17141093750150024593 10814065146863110870 12175750440965838650 11685346321079297064 1996909699986793960 9502161403994620920 9651251517038859707 2129386165825506633 1069638566744946077 11167248551471865914 2726375114942260340 13434411708576654830 8765355433607488882 6129709872671409976 9548146837963967436 4011488145297983194 3832308005970927789 3931266667904210030 7539041779210119798 16212529867945323047 4591653488086093814 277213932549667972 278122945418701599 11315344227461011092 10086353296930131079 482874922354171715 15708090525548901359 12702854494107501592 16513366796795436437 4413658776737102303 14814891219929942413 13354779124520977093 13883255658126185415 11490365953158404497 4409281657046089303 5721246454795443173 4531120770926329723 14710741123555098269 12481416086782401612 11733776908980202704 7995382849295220582 15144190873086898025 14250365214999194733 11582311905865260235 4953192345583175778 12940120565240116509 15684946686593533724 7342365932502707673 14649874352976828942 14858715215100510291 16730745557373346876 4134239678716507499 1952654863924915320 4475727495520166851 6582713268609383049 12705224025338237533 8627611528392496793 3416396742242687775 11284067574183962730 12537268037855760075 14959011011211103461 7318499001939830833 15949984880212165715 12878246197760763273 12440347004709469349 7188314001484662142 4484267444541622498 3655172552164658903 8112130167182144952 2854236796306709043 12057074619388986535 5035782340246703666 16667542275743946298 12726870170967132896 1645803050732181883 7996104124465279817 17578166672346274185 8101239069584711646 8292809626987207951 11584889428730419737 2487448773729080689 4937119501021068949 13952971348178814910 5126539285209499943 2666440239161296619 10830544976146702147 14114029476367262737 5298169497068558497 10812743932256860046 13063474326881785689 5102762899059826748 4329994349981053472 17382656930098332256 15612886095597520326 16774783215315328715 15782286374411520124 167671787960056135 4659855592222742626 6011849011848053936 15913836517350874071 2789403379225752953 5917366350505720176 3718274309616048551 5834670525559556352 6614239712683548963 17261449296890581454 5957398643208039843 16720996438303420074 12371365960547361884 14879460289199290634 863297526229952644 12579151080562903974 9289181422515269085 18381556161724177167 10816714560651786156 8052198848778231092 11449169858628480669 17142174596015557309 1638241870312751442 17489191086346885539 8103925679143645498 7706611297811686843 10450687644749317136 1408115301122970768 14137401818075486302 8065408624645930561 1358762286173075016 12904427066512217818 9981182286303651929 2030322821980927357 2178813241083810469 16409225255293757849 8433815546548766808 8916037023719608558 6173931575283429476 10105918971384939324 560081124728109131 15238672978454757097 3232517577374401333 13743666900879992029 753970918932506747 8413351304583906893 1660823227376315274 15309539015371702600 11933929533260927501 4940138987859710884 1859299234811393957 2997421920000965402 4797371100814687974 12738664301756466652 18045056209539726623 8390925750308533059 5896224488620381141 15636857115750396339 18155027908960699739 16677047978075467365 7842847655645048896 5386542283704942723 3966219085505660297 4448846423966415672 12437969080481170817 6774597268878130161 166660782571240903 5587915601237135343 9416883430459504447 2052773279276237198 13155386600722652267 9420153018821026670 17551227910121524005 4349924455943806709 7794596490976185891 3696618771820547094 15525239726579796215 350825482135200607 15941943581662457048 2507632380696955063 17360484032859882087 6053591163356581200 765632316159293731 10341102410703338586 13057015065986660103 14819898513794457565 9674878340470452476 12847056451360341186 8259411211740580271 1325267858213909755 13833263353162153021 17329866984778088895 3179852685277435345 9902687533533396107 6372834797376264472 2389425160590356452 4360952262992887794 4978256826528321284 155
next_genome_id: 4700
next_species_id: 65
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [9, 5, 21], [10, 8, 23], [11, 6, 25]]
  splits: [[0, 6, 11], [2, 5, 9], [4, 8, 10]]
genomes:
  - id: 4600
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9506862324855887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47354990059259344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.787472851464386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8242483884006115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18216287993587454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22286152846455615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9628919933726592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.286986266891111, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6027608019740969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6787001454623576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5716899370622579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41223584627965937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.612646493120186, enabled: true}
  - id: 4601
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.60455724881441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0812049049715844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42866701366492627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7778481790845847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35114633394099304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.227179379719212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.34568755470817786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7918685686933393, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44694487009864914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.219997156502635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.315241396212066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.016232015249634246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1842453292549289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6800939922947433, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04743302623311191, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9499592816813927, enabled: true}
  - id: 4602
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6805117809928838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5325959781121685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.175025951542271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9639288575051136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.115571716058988, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19016059458317947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0739884714925494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6746781444708392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46326771916856846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.020326725716653893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3400160156356822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8318835978415035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.881544474989542, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.270065312459704, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8669583115067814, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1842453292549289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1744206030878365, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11010359053568591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.05499121541133456, enabled: true}
  - id: 4603
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7733148906064937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6310222937828054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.854966487622169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47354990059259344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7778481790845847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8172459451776592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.506787565765201, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2356135952294845, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07245031931193263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3400160156356822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.577565893173704, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.990648447544204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.82908736703256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11469728413403257, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8077774158758055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1744206030878365, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11010359053568591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6723062817791121, enabled: true}
  - id: 4604
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08905664066363261, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9506862324855887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47354990059259344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.046325342852402, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14518593669842783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22286152846455615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10529573361754646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12404314582700016, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6027608019740969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6787001454623576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08659813235169556, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42173690325658014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41223584627965937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.182116528089123, enabled: true}
  - id: 4605
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.440440704915961, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3746469724229235, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9506862324855887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8732844021126145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9362667387551655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35114633394099304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6100368495267596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22286152846455615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9628919933726592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.286986266891111, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.654251164439054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.016232015249634246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5716899370622579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09453552071179082, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.034144518593912, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.612646493120186, enabled: true}
  - id: 4606
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6805117809928838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3422811480462746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7631833532816108, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.556247881718354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29925766369726187, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4484931028107604, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9108006541766438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7467052422032832, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4566648904807292, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.012410095490124673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.470490268811163, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.25667036845018, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17100131715635858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1842453292549289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1744206030878365, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7159504837811828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10796413446098252, enabled: true}
  - id: 4607
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6805117809928838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9426859009380522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.061966958019407714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1879494876408154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42866701366492627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4524790656022805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35114633394099304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1133845053435865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48608145898434385, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4566648904807292, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44694487009864914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.219997156502635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9876417663430508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8023250121987542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1842453292549289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21634208215843892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9248331204982707, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9499592816813927, enabled: true}
  - id: 4608
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2375983069506074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1271742150839994, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9685931419309061, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.53383445490876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.787472851464386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35114633394099304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9442876326320189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18216287993587454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07245031931193263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31060749973345236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44694487009864914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.142295477898833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.315241396212066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6787001454623576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1842453292549289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21634208215843892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06248632977262808, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9499592816813927, enabled: true}
  - id: 4609
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2132061871067803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.074413203398802, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6669874605134624, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47354990059259344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.787472851464386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06131733477220297, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8242483884006115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18216287993587454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.48384839948842834, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5024235606821985, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.039251779731599545, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.604800775890709, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6027608019740969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9735829266313343, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8077774158758055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1744206030878365, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23632441189944348, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6723062817791121, enabled: true}
  - id: 4610
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7733148906064937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.924547687012809, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2540600927594969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.843461761125166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.506787565765201, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14518593669842783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.020326725716653893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3400160156356822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04204767096368586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.437050421675306, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.270065312459704, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8669583115067814, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4138835357283994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5584024108003941, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11010359053568591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.612646493120186, enabled: true}
  - id: 4611
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.361399990820786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7733148906064937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5202350790502563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.854966487622169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9244195393111665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3078637236289494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5102509527075407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8242483884006115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11902882296495158, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.020326725716653893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4051726665201043, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9628919933726592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.286986266891111, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.869778964606233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8669583115067814, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2966454843309352, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.019628691144828764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41223584627965937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.612646493120186, enabled: true}
  - id: 4612
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12671940494597966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9506862324855887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1758332889764462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42866701366492627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22344503786710435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2505967603906618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8242483884006115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.772720871130445, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22286152846455615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31060749973345236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.579276101671621, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.286986266891111, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.3344874925545285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6787001454623576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1842453292549289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41223584627965937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.166993724692062, enabled: true}
  - id: 4613
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5814712246657388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2773896860967019, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7108001044702743, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20271249144318151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14518593669842783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07245031931193263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31060749973345236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44694487009864914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21578243624088222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.82908736703256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11464612870848029, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0239204240790105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5280648444587571, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40536435363640444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6723062817791121, enabled: true}
  - id: 4614
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.60455724881441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25580513521822706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.040519747936592, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2540600927594969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0693626172248607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2505967603906618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8242483884006115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18216287993587454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15199559405072913, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04204767096368586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6697557413622777, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7774866535847575, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0757849706029368, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6741117526148257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5183816677391375, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.612646493120186, enabled: true}
  - id: 4615
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.60455724881441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3097041729764354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.140441770895151, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9685931419309061, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42866701366492627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7778481790845847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35114633394099304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1133845053435865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07245031931193263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5441091978047643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44694487009864914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.219997156502635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.315241396212066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.016232015249634246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0327321501829951, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21634208215843892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06248632977262808, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9499592816813927, enabled: true}
  - id: 4616
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5014488918664708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8444947433582837, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3422811480462746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7664996412252162, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42866701366492627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7778481790845847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4484931028107604, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.865108447522067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7467052422032832, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.28767592152273314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44694487009864914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.398195897290573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9436491686266255, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8023250121987542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.839842990007748, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21634208215843892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06248632977262808, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.371615954558588, enabled: true}
  - id: 4617
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.60455724881441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.140441770895151, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9685931419309061, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42866701366492627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7778481790845847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35114633394099304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5023368906907617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07245031931193263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31060749973345236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44694487009864914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.282544134958557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.315241396212066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.016232015249634246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2135630900590024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31948116751452715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06248632977262808, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.837107367302412, enabled: true}
  - id: 4618
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9506862324855887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47354990059259344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.787472851464386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6813802813084869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3776808806321852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18216287993587454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.33273412756275783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9628919933726592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.286986266891111, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6027608019740969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6787001454623576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5716899370622579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41223584627965937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6188134110444472, enabled: true}
  - id: 4619
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6805117809928838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3422811480462746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1879494876408154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.556247881718354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7778481790845847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4484931028107604, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9108006541766438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47304913878527777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9095200435567428, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4566648904807292, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8473860472706859, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.225691087170146, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.913067150449803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8023250121987542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1842453292549289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4370318009279134, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1280160060805131, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.05499121541133456, enabled: true}
  - id: 4620
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6805117809928838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20059154813338345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6904698261052093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25580513521822706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.110578965994732, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42866701366492627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7442485991889229, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2505967603906618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9108006541766438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18216287993587454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07245031931193263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31060749973345236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44694487009864914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.470490268811163, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.3344874925545285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0757849706029368, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1842453292549289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1744206030878365, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06248632977262808, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3735143840760824, enabled: true}
  - id: 4621
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9622198364891559, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8841938195270698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2773896860967019, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.854966487622169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2881866887924608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2679368969781661, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5102509527075407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.506787565765201, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2356135952294845, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8154175176835403, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31060749973345236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9724831058968229, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.806575378896769, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.82908736703256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11469728413403257, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2966454843309352, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49752110740103084, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.025562560838931214, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.612646493120186, enabled: true}
  - id: 4622
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47354990059259344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.826350930596292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9228437287978346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12665421454093295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.4250109657427603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6027608019740969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11469728413403257, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8077774158758055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28465621424463483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6723062817791121, enabled: true}
  - id: 4623
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.361399990820786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16520634157225755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0812049049715844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5071835844167605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9244195393111665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7162235808369799, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1668507360493217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8242483884006115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16079513700167208, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.34568755470817786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8685602010290303, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.828333787603931, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.286986266891111, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3547720644871284, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21831615905368612, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12025678528383765, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41223584627965937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3141641332299616, enabled: true}
  - id: 4624
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7733148906064937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25753442544205485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.854966487622169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14618059510045572, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2679368969781661, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5102509527075407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9669619295601193, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2356135952294845, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.020326725716653893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3400160156356822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.577565893173704, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -5.456973525173747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.270065312459704, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8669583115067814, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2966454843309352, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.019628691144828764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11010359053568591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.612646493120186, enabled: true}
  - id: 4625
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.60455724881441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1391738861308207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6992612438209682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42866701366492627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7778481790845847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26291955880412354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9108006541766438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7467052422032832, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4566648904807292, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03291048664583057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.470490268811163, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.315241396212066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.016232015249634246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1842453292549289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21634208215843892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06248632977262808, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07965157610006755, enabled: true}
  - id: 4626
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2132061871067803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2773896860967019, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47354990059259344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.71162016773089, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38545585300543994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14518593669842783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06008863970797096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04204767096368586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5393846317906976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.82908736703256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6787001454623576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8077774158758055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8157548970723438, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41223584627965937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.612646493120186, enabled: true}
  - id: 4627
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5159422187735532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6877583900383111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.646211241521979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2295623563774223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6245357032323415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8535247644397037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4628
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5159422187735532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0955553181543443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6877583900383111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.646211241521979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2295623563774223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.366049690012697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8233356544641527, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.41793026400169, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6245357032323415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6204825730872465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4629
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7659288842365438, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.45329776041169223, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9926549140489622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8342170833059319, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8148908006386888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2295623563774223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7552742329833533, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5359091858270317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6027608019740969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.527594637721709, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5726645218456583, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20122994237283776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4630
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7678641894787301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0473543727087953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0379102511351963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.646211241521979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.186562475747158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2570737404467758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37887919236446777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9264542067784672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.815159032933214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.861723150905839, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4631
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8730643783235961, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5531158125657564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.646211241521979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5337516410124326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.427552902683086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32245601263160256, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7385406326666208, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7552742329833533, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6027608019740969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6245357032323415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3642535121908557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5005630682957734, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4632
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0291416534277733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0379102511351963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9926549140489622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2295623563774223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04903891801002144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4500696426403554, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7552742329833533, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23438073446575813, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.99667072465307, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.4822855283467335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5108497547386089, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6745120774611293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8988027356107126, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5118760514019234, enabled: true}
  - id: 4633
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5797568408127203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8730643783235961, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0174837667257177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.646211241521979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0436466297528888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13912219315243796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2295623563774223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.882702590329512, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7552742329833533, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5276877343008526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2439639668006626, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.4822855283467335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3001228928661828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8535247644397037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4634
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.247370850736614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0009374988317696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8947235096843499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.646211241521979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7862493763193903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7864735182217217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6455077818751458, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.030716412616966254, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9663256615636993, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3919804737216075, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9036091010239357, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6149887649141367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8535247644397037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7461581753990056, enabled: true}
  - id: 4635
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5159422187735532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.661718177148048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4628905292914715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7021047908048623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3021797959473618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4309830177150252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31957793481842467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2295623563774223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.35994918886926, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8535247644397037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4636
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2460476583553937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.079665381028294, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.45329776041169223, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6997192524341773, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2618932645220275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13912219315243796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2295623563774223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04903891801002144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7552742329833533, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6027608019740969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.4822855283467335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11187965426416546, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6745120774611293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8988027356107126, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8691977394876904, enabled: true}
  - id: 4637
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3353965165412083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.453299174313046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0379102511351963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8327571564169507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.039674150713185974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7862493763193903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7864735182217217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7471768969061046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7445589787981227, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.6327252775862426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.527594637721709, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6149887649141367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20122994237283776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4638
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0291416534277733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06754693374198428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.646211241521979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7862493763193903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.467740946831681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05977274696767354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.13249111393473317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6245357032323415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03921086397490253, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6149887649141367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5116064539395047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5721715895283987, enabled: true}
  - id: 4639
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8818970451000774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0291416534277733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06754693374198428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.646211241521979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9262450340599309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09376010827466953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8467079449343567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6845942310532787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11716084473560884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6245357032323415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8988027356107126, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2067027353977685, enabled: true}
  - id: 4640
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8818970451000774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0291416534277733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.960303263456106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09727303815910918, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.646211241521979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12596961733747136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8106457339545117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8502402276135002, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0967612647656972, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1967713889151845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6245357032323415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.36173366053121525, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4412550952980451, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8988027356107126, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.899046068044469, enabled: true}
  - id: 4641
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.7090282664838883, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0291416534277733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.530304279809885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7374284293807415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.646211241521979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16672970167195955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6465864589056494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4700868040858752, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6510961216349722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18641816029762912, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6245357032323415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8988027356107126, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4642
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3353965165412083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0291416534277733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0473543727087953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0379102511351963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2234332375481143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1794194086023635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38480366188490844, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7609229181760776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4586041104886746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7445589787981227, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20745948831165106, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.6327252775862426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.527594637721709, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7378230036458163, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20122994237283776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4643
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9612629077727495, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2466918687851707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11161909020407002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2212984796954673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.00925760180951185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.861643360725701, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0493491259713121, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04304383770065745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6245357032323415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7447081893086773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8535247644397037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4644
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8818970451000774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6149133553531663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1703057719130356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06754693374198428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.646211241521979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.667547346094589, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7787648102207538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.088991104007715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.36173366053121525, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8988027356107126, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5721715895283987, enabled: true}
  - id: 4645
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0291416534277733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6629460748408322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.027882559529405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10061780321371439, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2295623563774223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5361682790709049, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5239540043892931, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0152287903970494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.826758015594868, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7039406362134915, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4646
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3233969066780171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.750688582481677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6877583900383111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2594618137375604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23752791918060367, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7862493763193903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2295623563774223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08830928724090653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7552742329833533, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.689931360067283, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6245357032323415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5587988704018436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6745120774611293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8535247644397037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4647
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5159422187735532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7971209481985186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7633546289424418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7864735182217217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8137367076490354, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8468906530137505, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1682903766532808, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1125489689810903, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6245357032323415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5099567825330055, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9809445046023316, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6525639963733373, enabled: true}
  - id: 4648
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8818970451000774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0291416534277733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.479888910563349, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46952733023302407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7467097253068595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7170180376560205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17323345603958995, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4768520530576477, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.36173366053121525, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19577040278779267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5721715895283987, enabled: true}
  - id: 4649
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0094753078234024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.157178578309523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18393684856034737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9885147534842298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3204113160988614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051743799939469204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7953335431325759, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08360017677413281, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23880574554423944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.039123424823654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9645043122702258, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.885937927556674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.731476341517284, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3431536082745215, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4026485042966592, enabled: true}
  - id: 4650
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.708715650338298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0094753078234024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.157178578309523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48275225864642746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9885147534842298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2664825829149198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08885091350740348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7101477879071162, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08360017677413281, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23880574554423944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2085263210664048, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.885937927556674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6552759694959014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1243987390645234, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4651
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4530785097373545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13575665960505745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02867659327660052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.854030990073776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46269648566556565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0099415282693405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7370180018839663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.655119277227385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7953335431325759, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1217484709109888, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23880574554423944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9731120073736239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0128293281246807, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.522742640732351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3896298130759557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8479475733779993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4652
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5984461975832496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.157178578309523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18393684856034737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9885147534842298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3204113160988614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17444466136488226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7953335431325759, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08360017677413281, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6071423661195903, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.15449289103340158, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03196267114229201, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.366110853035942, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1099811106805815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3431536082745215, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4026485042966592, enabled: true}
  - id: 4653
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.077259280343997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4530785097373545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6954904685067991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8351480950386476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.904907977841691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7400223952517515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46269648566556565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.67431564347308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.939695660829205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.655119277227385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0938562060659565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19810591943026007, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.059405006521315806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9731120073736239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.046177234427516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.522742640732351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3896298130759557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8479475733779993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4654
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.708715650338298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4530785097373545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7071838306825519, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5135090231649994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8053027178744459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5029234251815513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09774991459136961, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5526740560612784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.655119277227385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7101477879071162, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3820142506930675, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23880574554423944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.912335023880633, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.522742640732351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7319090428747868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.736573461176895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4655
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.708715650338298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5375679071681667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.157178578309523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48275225864642746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8053027178744459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2886830666627609, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15858056149302105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.655119277227385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7101477879071162, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6248761032623671, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23880574554423944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.039123424823654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6020752406522158, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.885937927556674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.731476341517284, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3431536082745215, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4656
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.708715650338298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8048558893016993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.885628592249291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48275225864642746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1612173170273814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6559726031910242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05297384685063489, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9928830031442195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.655119277227385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.014160040836613041, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3707187179453087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.14630715770260277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9731120073736239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7302433097862572, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1169721673240374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7319090428747868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7428314689938522, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4657
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1531152338317656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20217272940988268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.885628592249291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8245248425335296, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9573570486941463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.836996932382669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6344434381471193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7883485803266397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.939695660829205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8711597699999374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7953335431325759, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08976470227141947, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23880574554423944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0427748549927194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.522742640732351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3896298130759557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.998325768362876, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4658
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.708715650338298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4530785097373545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7071838306825519, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18393684856034737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2291936401387431, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9885147534842298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5416433636836749, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.389278662380209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051743799939469204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7953335431325759, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6248761032623671, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23880574554423944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1186964460416373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.885937927556674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4542544558180657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3431536082745215, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.050003467543517796, enabled: true}
  - id: 4659
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0094753078234024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.885628592249291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6520335101585726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.854030990073776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.939695660829205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.655119277227385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7953335431325759, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08360017677413281, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09815357781405265, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9731120073736239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6617193921727675, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5453088621024473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.522742640732351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3896298130759557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3431536082745215, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4026485042966592, enabled: true}
  - id: 4660
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.708715650338298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4530785097373545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.885628592249291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37430214325547806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8053027178744459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46269648566556565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2664825829149198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.655119277227385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7101477879071162, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3707187179453087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3634571630734909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9731120073736239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.016970502245419, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3896298130759557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8479475733779993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4661
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1812548870320083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4530785097373545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.885628592249291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13084593295785601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5216725679983547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9895777653374668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.857320022303093, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.939695660829205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008938697190137401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7801447945268708, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41820030285586657, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23880574554423944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9731120073736239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.522742640732351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22834276570765466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8479475733779993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4662
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0094753078234024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4480610972309789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18393684856034737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3420537055669244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.597015232648657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28271984652238996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3204113160988614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.655119277227385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7101477879071162, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08360017677413281, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15658684256529687, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6516253554367704, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.152870054611476, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.885937927556674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.731476341517284, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3431536082745215, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6421087974954492, enabled: true}
  - id: 4663
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5752455527314844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0094753078234024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.157178578309523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18393684856034737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.280192677537592, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9885147534842298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1649642650997465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9031166083362456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7953335431325759, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08360017677413281, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3570305886023723, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.039123424823654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9645043122702258, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.885937927556674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.731476341517284, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3431536082745215, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4026485042966592, enabled: true}
  - id: 4664
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.971715099006029, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.157178578309523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48275225864642746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5713251657330418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8053027178744459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05297384685063489, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3204113160988614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051743799939469204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7101477879071162, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6248761032623671, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23880574554423944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.039123424823654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2683452068519254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.021995986427831, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4031740744066212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4665
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4530785097373545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.885628592249291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18393684856034737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.854030990073776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20721060568902205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7883485803266397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7080102920064679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9897086747193844, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1112989581419703, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3707187179453087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23880574554423944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9731120073736239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44448378690853785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.522742640732351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.168275385802162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8479475733779993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18128869041396567, enabled: true}
  - id: 4666
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0094753078234024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.157178578309523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18393684856034737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259532330784676, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4249182387795298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6416907139386698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6893669330297993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6398860459296376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7953335431325759, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08360017677413281, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23753266859628297, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.039123424823654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9645043122702258, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.885937927556674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.731476341517284, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3431536082745215, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4026485042966592, enabled: true}
  - id: 4667
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4530785097373545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.885628592249291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13084593295785601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.854030990073776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46269648566556565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7883485803266397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8301707133575547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.655119277227385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7953335431325759, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3707187179453087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.093153807949999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5249647216432287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4865104406273328, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.522742640732351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3896298130759557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8479475733779993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4668
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.708715650338298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4530785097373545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8797192057691988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48275225864642746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8882834067306227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3270680333568134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48330170318077603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2664825829149198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.655119277227385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7101477879071162, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5381848139529, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16459000829429304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9731120073736239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27255620349571785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9737882948259904, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.522742640732351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8947202327820074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4031740744066212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4669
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.136755607442796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.885628592249291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13084593295785601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.854030990073776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46269648566556565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8380747484032879, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.939695660829205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.655119277227385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7953335431325759, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3707187179453087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23880574554423944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5904860630703705, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.522742640732351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3896298130759557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8479475733779993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4670
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0094753078234024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0347156482689788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48275225864642746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8053027178744459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05297384685063489, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.794019757200219, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051743799939469204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7101477879071162, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6248761032623671, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23880574554423944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.039123424823654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9645043122702258, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.522742640732351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7319090428747868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3431536082745215, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4026485042966592, enabled: true}
  - id: 4671
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40325767003806967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1030942404016102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2476639496707529, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07499189749061674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5096392559576267, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.021514304183794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4499766099834588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7409406306170244, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.699404229271803, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5131024021971533, enabled: true}
  - id: 4672
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42956724021794657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5932951796341128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2466740063817319, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9376906463871127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40325767003806967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05365636992956971, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2582926399267577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5670084481919972, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11167245791349345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8589594444387565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5096392559576267, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2536725385998695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4499766099834588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9381389184487019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2056268676525208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2152002236803385, enabled: true}
  - id: 4673
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2531520818287434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5396448722730792, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.07346848380657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4678916349691211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2476639496707529, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07499189749061674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5096392559576267, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.8006897295332602, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4499766099834588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.026513154650172507, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5627149059692276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.007085409380061414, enabled: true}
  - id: 4674
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5932951796341128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9376906463871127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20089795307648997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.011392031165143646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2582926399267577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.324057452117804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08901444555474694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.25565753659933843, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7765338278789515, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0989934334926579, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.290104003875771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4499766099834588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4762339051394702, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2056268676525208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2152002236803385, enabled: true}
  - id: 4675
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4974469850699603, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7540184589814615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1030942404016102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2476639496707529, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1926651360123617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34228072905719253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17167843301729022, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5071380048414476, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5096392559576267, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.216150813402984, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4499766099834588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7409406306170244, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5990479168606078, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7982237880309384, enabled: true}
  - id: 4676
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5362136872859866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3984080878117373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2344553993621371, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.720734117020823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5789683943915338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5908613269069434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39965304091807674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8998471608134264, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2361117435402823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3446433572607415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.118046093565239, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.455616599630956, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48829691094512356, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5627149059692276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9062462753277536, enabled: true}
  - id: 4677
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5753519911626517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8310222452842049, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.537122531626651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7867281780697353, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48705039157746366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6704416260465818, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.635359575051, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6254812793367572, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04909377536387566, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2536725385998695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9734728228054034, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9788376359275668, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2152002236803385, enabled: true}
  - id: 4678
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2344553993621371, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2527228020289596, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.023409800478005116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39965304091807674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1935609726931746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17631266960294711, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3410905501246362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29705064179079343, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0768034608195545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7731915030324967, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9333703845825327, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7396764668224876, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2152002236803385, enabled: true}
  - id: 4679
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5932951796341128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9376906463871127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20089795307648997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2582926399267577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.324057452117804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7530276039860939, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3164088514320493, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3446433572607415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2536725385998695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4499766099834588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2056268676525208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6417078681381476, enabled: true}
  - id: 4680
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5932951796341128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7917448408766119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20089795307648997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1030942404016102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7765338278789515, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3446433572607415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.021514304183794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7978617204404248, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4499766099834588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7409406306170244, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5711284061737916, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3499317095229546, enabled: true}
  - id: 4681
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.941203849682358, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5175909573862008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13646505640820084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.716256769629224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20089795307648997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2582926399267577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.324057452117804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11167245791349345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7765338278789515, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3446433572607415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2536725385998695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4499766099834588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2056268676525208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.631067023592492, enabled: true}
  - id: 4682
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9845156423953212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4537487495678407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5618623520398036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5586505271332398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2476639496707529, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1151412189153063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3702433584373321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2361117435402823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12404314582700016, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.462847549816467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6048116865791222, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6559210220566873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2378832084561865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8847550325925293, enabled: true}
  - id: 4683
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5730992133095212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7682397259004906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39965304091807674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17631266960294711, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07499189749061674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5096392559576267, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0768034608195545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4499766099834588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1579460157310173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5627149059692276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2152002236803385, enabled: true}
  - id: 4684
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5713830181463715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4677700046104665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12201103966301627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1030942404016102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6018822925024512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6654876447368698, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3285833465434698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3410905501246362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3446433572607415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.113303335020016, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07903125761973051, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49144598354728886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48829691094512356, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5627149059692276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16786106206941823, enabled: true}
  - id: 4685
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.015351149604319, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40325767003806967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1030942404016102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2476639496707529, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03908985375189161, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07499189749061674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5096392559576267, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.021514304183794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.43639840199292623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4499766099834588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7409406306170244, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.699404229271803, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6678438606863125, enabled: true}
  - id: 4686
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17468381498614632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.750958699321391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8390339258049245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.509868956172438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9248282672553222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1030942404016102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36995347422466185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2582926399267577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.324057452117804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7765338278789515, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46576197218773846, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.021514304183794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4499766099834588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2056268676525208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2152002236803385, enabled: true}
  - id: 4687
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.42794972541174847, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4537487495678407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4677700046104665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.537122531626651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6795255279807701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2476639496707529, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.889151460283049, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2747461501944923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3702433584373321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9548162357004695, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.061427241180280645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.021514304183794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8410606931588164, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7731915030324967, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48829691094512356, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5627149059692276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1548623785889438, enabled: true}
  - id: 4688
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7668487777017927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2344553993621371, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.537122531626651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.027335019992917986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4655991493628457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17631266960294711, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7500715874250073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12404314582700016, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0768034608195545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3004276163537671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38778679547064443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.105664951954985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2152002236803385, enabled: true}
  - id: 4689
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9845156423953212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6751776441359298, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.537122531626651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2476639496707529, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1151412189153063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17631266960294711, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2361117435402823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04200447745239494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.462847549816467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3004276163537671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7242857531736469, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5627149059692276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2152002236803385, enabled: true}
  - id: 4690
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7007143641961977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5144656732881545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5713830181463715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.537122531626651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1030942404016102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6018822925024512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8998471608134264, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2361117435402823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12404314582700016, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.021514304183794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2782788566719979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4623942581782003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6559210220566873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8861133466846247, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04822781684605748, enabled: true}
  - id: 4691
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22588578014173755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2702342762554197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.533662250787587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5713830181463715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4677700046104665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10675363066867355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1566617241571824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6018822925024512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.776764420158608, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3410905501246362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3446433572607415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.021514304183794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07903125761973051, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7731915030324967, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48829691094512356, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2496553519905995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6353246330810547, enabled: true}
  - id: 4692
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9376906463871127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20089795307648997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1030942404016102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2476639496707529, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5709787529377672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8958288763545623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7765338278789515, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6403046670681045, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2536725385998695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4499766099834588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7409406306170244, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.699404229271803, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5131024021971533, enabled: true}
  - id: 4693
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47531446419756984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0339608470378474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40325767003806967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1030942404016102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2476639496707529, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8998471608134264, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3410905501246362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8178502606466673, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.573014480682307, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07903125761973051, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7731915030324967, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7409406306170244, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5627149059692276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2173130054324688, enabled: true}
  - id: 4694
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33266074700115666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5932951796341128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9613250547303182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3178460327080022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20089795307648997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09335861438649876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1277062464800673, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0512742711948907, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5650053348179973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3446433572607415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2536725385998695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0913100374430795, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8152991919172923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14663677767582164, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7454572316049366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2898753057471906, enabled: true}
  - id: 4695
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0378304495432915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9845156423953212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4537487495678407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08012228456300403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9342618084105907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2476639496707529, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1151412189153063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3702433584373321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2361117435402823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16146121287257498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.462847549816467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3004276163537671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6559210220566873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9788376359275668, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2152002236803385, enabled: true}
  - id: 4696
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5587171401569995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5713830181463715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9224958214299168, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17249369757534913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1030942404016102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6018822925024512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8998471608134264, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6150894658512538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3410905501246362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3446433572607415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.6477240373037487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07903125761973051, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7731915030324967, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23466223064386765, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5627149059692276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04822781684605748, enabled: true}
  - id: 4697
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3934854098485996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4677700046104665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20089795307648997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1030942404016102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46075079861695367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2582926399267577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6314150037588775, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11167245791349345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7765338278789515, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3446433572607415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.021514304183794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7731915030324967, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5627149059692276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2152002236803385, enabled: true}
  - id: 4698
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9929329544504137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2344553993621371, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40325767003806967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6842149874447003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39965304091807674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.940672779980487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9066430514588655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17631266960294711, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24763235038919035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12404314582700016, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0768034608195545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.455616599630956, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5627149059692276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2152002236803385, enabled: true}
  - id: 4699
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4229607839275569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3014016231918863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5263340259000912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3071941586181689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9373300580780601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5217480131944052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11167245791349345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07499189749061674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5096392559576267, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.021514304183794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8427392906407865, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4499766099834588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7409406306170244, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.699404229271803, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5131024021971533, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 14
    created: 0
    members: [4600, 4601, 4602, 4605, 4606, 4607, 4608, 4609, 4610, 4611, 4612, 4614, 4615, 4616, 4617, 4618, 4619, 4620, 4621, 4622, 4623, 4625, 4626]
    representative:
      id: 4544
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.3396879408386977, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9506862324855887, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6845244750407287, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.30161656381816493, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.35114633394099304, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.6303626792414567, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.18216287993587454, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.2508229465722134, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.15706266653486234, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9628919933726592, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -4.219997156502635, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.939460235303506, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8023250121987542, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.256986972479142, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5816584756526604, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.06248632977262808, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3141641332299616, enabled: true}
  - id: 32
    best_fitness: 10
    last_improved: 41
    created: 17
    members: [4627, 4628, 4629, 4630, 4631, 4632, 4633, 4634, 4635, 4636, 4637, 4638, 4639, 4640, 4641, 4642, 4643, 4644, 4645, 4646, 4647, 4648]
    representative:
      id: 4558
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.888121253357619, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5159422187735532, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6877583900383111, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.646211241521979, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2295623563774223, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.24552613864924683, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.9663320367657025, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.4515494018305608, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8535247644397037, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.5993622715760822, enabled: true}
  - id: 50
    best_fitness: 10
    last_improved: 40
    created: 39
    members: [4649, 4650, 4651, 4652, 4653, 4654, 4655, 4656, 4657, 4658, 4659, 4660, 4661, 4662, 4663, 4664, 4665, 4666, 4667, 4668, 4669, 4670]
    representative:
      id: 4573
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.6035921552998125, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.4530785097373545, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.157178578309523, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.48275225864642746, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.854030990073776, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.2962195648811219, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.8242483884006115, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.5334948625771732, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5104935118828995, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6248761032623671, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.23880574554423944, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9731120073736239, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9645043122702258, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.5467703296572743, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8847326356959344, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.3431536082745215, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5484932692075345, enabled: true}
  - id: 57
    best_fitness: 5.996579084997267
    last_improved: 45
    created: 43
    members: [4603, 4604, 4613, 4624, 4671, 4672, 4673, 4674, 4675, 4676, 4677, 4678, 4679, 4680, 4681, 4682, 4683, 4684, 4685, 4686, 4688, 4689, 4690, 4692, 4693, 4694, 4695, 4696, 4697, 4698, 4699]
    representative:
      id: 4533
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6286118888941408, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.998181868989723, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.854966487622169, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.06554076305421014, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.5102509527075407, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5328341382020753, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.22286152846455615, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.36359665692642207, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.1147680855970658, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.12404314582700016, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.677437415162381, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8669583115067814, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.013355013438957508, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7825115628724646, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.40536435363640444, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8884149851711045, enabled: true}
  - id: 64
    best_fitness: 0
    last_improved: 46
    created: 46
    members: [4687, 4691]
    representative:
      id: 4687
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.42794972541174847, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.4537487495678407, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4677700046104665, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.537122531626651, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.6795255279807701, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2476639496707529, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.889151460283049, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.2747461501944923, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.3702433584373321, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9548162357004695, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.061427241180280645, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.021514304183794, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8410606931588164, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7731915030324967, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.48829691094512356, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.5627149059692276, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.1548623785889438, enabled: true}
champion:
  fitness: 10
  generation: 14
  genome:
    id: 1402
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9506862324855887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47354990059259344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.787472851464386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8242483884006115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18216287993587454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22286152846455615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9628919933726592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.286986266891111, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6027608019740969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6787001454623576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5716899370622579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41223584627965937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.612646493120186, enabled: true}
history:
  - [0, 0.45869920280576154, 0.009383464711233127, 0.06244287513273736, 0, 59, 4, 6, 20, 0]
  - [1, 0.45869920280576154, 0.021122829871986926, 0.07896290656228154, 0, 100, 4, 6, 20, 0]
  - [2, 2.1277797139073544, 0.03655761309860703, 0.21969575545669634, 0, 260, 3, 6, 20, 0]
  - [3, 2.1277797139073544, 0.03483054710483645, 0.21924834904932078, 0, 380, 3, 6, 20, 0]
  - [4, 2.1277797139073544, 0.05833539174705912, 0.28090662329956056, 0, 414, 2, 6, 20, 0]
  - [5, 3.0415918442928525, 0.12176468129462979, 0.45853455210470834, 0, 594, 3, 6, 20, 0]
  - [6, 6.158299082339453, 0.23713591201781933, 0.7971651417351949, 0, 650, 4, 6, 20, 0]
  - [7, 9.567466121405506, 0.5279750653577736, 1.7732640390940235, 0, 786, 8, 6, 20, 0]
  - [8, 9.567466121405506, 0.910399448306149, 2.006847009057025, 0, 871, 7, 6, 20, 0]
  - [9, 9.567466121405506, 1.2240125999308322, 2.3283390118169227, 0, 955, 5, 6, 20, 0]
  - [10, 9.567466121405506, 1.0950022351991118, 2.364799976074792, 0, 1033, 7, 6, 20, 0]
  - [11, 9.567466121405506, 1.4025897962530207, 2.415035595207062, 0, 1140, 7, 6, 20, 0]
  - [12, 9.567466121405506, 0.720790196146899, 1.7705882450559955, 0, 1222, 9, 6, 20, 0]
  - [13, 9.567466121405506, 1.1016613880836623, 2.206942024146706, 0, 1318, 10, 6, 20.01, 0.01]
  - [14, 10, 1.120669710260084, 2.2558618604569207, 0, 1402, 8, 6, 20, 0]
  - [15, 10, 0.8706647020926981, 2.076076890494995, 0, 1500, 5, 6, 20, 0]
  - [16, 10, 0.9733368791029523, 2.1082932235415672, 0, 1600, 6, 6, 20, 0]
  - [17, 10, 1.5390264588975504, 2.817644481867893, 0, 1700, 6, 6, 20.01, 0.01]
  - [18, 10, 1.3977379763914042, 2.6188762461473676, 0, 1800, 6, 6, 20, 0]
  - [19, 10, 1.6505575009913596, 2.9269178706537695, 0, 1900, 7, 6, 20, 0]
  - [20, 10, 1.4045911935829252, 2.6731405961428716, 0, 2000, 6, 6, 20, 0]
  - [21, 10, 1.610359693231768, 2.8396635931638445, 0, 2100, 6, 6, 20, 0]
  - [22, 10, 1.7819581990358941, 3.0931446310361115, 0, 2200, 8, 6, 20, 0]
  - [23, 10, 1.521081034848588, 2.6045855736025643, 0, 2300, 6, 6, 20, 0]
  - [24, 10, 1.7858204684551537, 2.9539395226421896, 0, 2400, 5, 6, 20, 0]
  - [25, 10, 1.6481810979224105, 3.016094595007515, 0, 2500, 5, 6, 20.01, 0.01]
  - [26, 10, 1.7926874059073725, 3.064357151510409, 0, 2600, 4, 6, 20, 0]
  - [27, 10, 1.501623579316368, 2.809189170174951, 0, 2700, 5, 6, 20, 0]
  - [28, 10, 1.8492052469899978, 2.912302977914191, 0, 2800, 6, 6, 20, 0]
  - [29, 10, 1.3979657044864187, 2.4943719075947857, 0, 2900, 4, 6, 20, 0]
  - [30, 10, 1.8693911781130086, 2.8290716101692355, 0, 3000, 5, 6, 20, 0]
  - [31, 10, 1.4692504940137336, 2.740443310521674, 0, 3100, 8, 6, 20, 0]
  - [32, 10, 1.3330780511815146, 2.4824402132296512, 0, 3200, 8, 6, 20, 0]
  - [33, 10, 1.1989799292520524, 2.53082819968536, 0, 3300, 7, 6, 20, 0]
  - [34, 10, 1.9386417652244419, 3.116647293476168, 0, 3400, 7, 6, 20, 0]
  - [35, 10, 1.2633512072312618, 2.6524982142512257, 0, 3500, 5, 6, 20, 0]
  - [36, 10, 1.638291955902137, 2.870110479917248, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 1.6665272090479575, 2.872366362733718, 0, 3700, 7, 6, 20, 0]
  - [38, 10, 1.6187912387267727, 2.639329993274897, 0, 3800, 6, 6, 20, 0]
  - [39, 10, 1.0927481184154457, 2.1501246508103145, 0, 3900, 5, 6, 20, 0]
  - [40, 10, 1.169952370597039, 2.3353931585614225, 0, 4000, 4, 6, 20, 0]
  - [41, 10, 1.3225023481663818, 2.4264581290792204, 0, 4149, 5, 6, 20, 0]
  - [42, 10, 1.4427396529562944, 2.562290502983367, 0, 4200, 9, 6, 20, 0]
  - [43, 10, 1.0607954530322379, 2.230735198684272, 0, 4300, 8, 6, 20, 0]
  - [44, 10, 0.9147058821276032, 1.8949992759616872, 0, 4400, 6, 6, 20, 0]
  - [45, 10, 1.3218853900656813, 2.2513841591913883, 0, 4500, 5, 6, 20, 0]
# checksum fnv1a64 a1e8d01bfc18bdd8
